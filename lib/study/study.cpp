#include "study/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "study/stability_bound.hpp"
#include "units/lattice_parameters.hpp"

namespace rbc::study {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

toml::table parse_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    fail(fmt::format("{}:{}:{}: malformed TOML: {}", path, e.source().begin.line,
                     e.source().begin.column, e.description()));
  }
}

/// Overlays `top` (sections of scene keys) onto `base`.
void overlay(toml::table& base, const toml::table& top, const std::string& origin) {
  for (auto&& [section, node] : top) {
    const toml::table* keys = node.as_table();
    if (!keys) fail(origin + ": " + std::string(section.str()) + " must be a table of scene keys");
    toml::table* target = base[section].as_table();
    if (!target) fail(origin + ": unknown scene section [" + std::string(section.str()) + "]");
    for (auto&& [key, value] : *keys) target->insert_or_assign(key, value);
  }
}

std::string text_of(const toml::table& t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

std::string number(double v) { return fmt::format("{}", v); }

// Each scene key as canonical text, in canonical order, for comparing scenes.
std::vector<std::pair<std::string, std::string>> flat(const units::Scene& s) {
  std::vector<std::pair<std::string, std::string>> keys;
  const toml::table t = toml::parse(units::to_toml(s));
  for (auto&& [section, node] : t)
    for (auto&& [key, value] : *node.as_table()) {
      // Numbers in shortest round-trip form (toml++'s own printing gives 3.2000000000000002).
      std::string v;
      if (const auto d = value.as_floating_point()) {
        v = number(d->get());
      } else if (const auto i = value.as_integer()) {
        v = fmt::format("{}", i->get());
      } else {
        std::ostringstream text;
        value.visit([&text](auto&& typed) { text << typed; });
        v = text.str();
      }
      keys.emplace_back(std::string(section.str()) + "." + std::string(key.str()), v);
    }
  return keys;
}

// Whether a case's canonical value of `key` is one of `wanted` (numbers compared as numbers).
bool matches(const std::vector<std::pair<std::string, std::string>>& keys, const std::string& key,
             const toml::array& wanted) {
  for (const auto& [k, v] : keys) {
    if (k != key) continue;
    for (auto& w : wanted) {
      if (const auto d = w.value<double>()) {
        double have = 0;
        try {
          have = std::stod(v);
        } catch (const std::exception&) {
          continue;
        }
        if (have == *d) return true;
      } else if (const auto text = w.value<std::string>()) {
        if (v == "\"" + *text + "\"" || v == "'" + *text + "'" || v == *text) return true;
      }
    }
    return false;
  }
  return false;
}

// The cases of study `of` (a file beside `study_path`) that pass the [select] filter.
Study select_cases(const toml::table& study, const std::string& study_path, const std::string& of,
                   const std::string& profile_path, const ExtraSeeds& extra) {
  for (const char* own : {"base", "pinned", "sweep"})
    if (study.contains(own))
      fail(study_path + ": a study with cases_of takes its cases from " + of + ", not from [" + own + "]");
  const std::filesystem::path other = std::filesystem::path(study_path).parent_path() / (of + ".toml");
  if (!std::filesystem::exists(other)) fail(study_path + ": cases_of names " + of + ", but " + other.string() + " does not exist");
  if (parse_file(other.string())["study"]["cases_of"])
    fail(study_path + ": cases_of must name a study with its own sweep, and " + of + " has cases_of itself");
  Study source = expand(other.string(), profile_path, extra);
  const bool replicated = study["study"]["replicated"].value_or(false);
  const toml::table* select = study["select"].as_table();
  if (study.contains("select") && !select) fail(study_path + ": select must be a table");
  Study out;
  out.replicated = replicated && source.replicated;
  out.replicas = source.replicas;
  for (Case& c : source.cases) {
    const auto keys = flat(c.scene);
    bool keep = true;
    if (select)
      for (auto&& [key, node] : *select) {
        const std::string k(key.str());
        const toml::array* values = node.as_array();
        if (!values || values->empty()) fail(study_path + ": select." + k + " must be a non-empty array");
        bool known = false;
        for (const auto& kv : keys) known = known || kv.first == k;
        if (!known) fail(study_path + ": select key " + k + " is not a scene key (section.key)");
        keep = keep && matches(keys, k, *values);
      }
    if (keep && (replicated || c.replica == 0)) out.cases.push_back(std::move(c));
  }
  if (out.cases.empty()) fail(study_path + ": select matches no case of " + of);
  return out;
}

}  // namespace

std::string case_name(const units::Scene& s, const units::Scene& reference) {
  std::string name = fmt::format("ca{}_lam{}_eps{}_", number(s.flow.capillary),
                                 number(s.cells.viscosity_contrast), number(s.adhesion.energy));
  name += s.cells.count ? fmt::format("n{}", *s.cells.count)
                        : fmt::format("phi{}", number(s.cells.hematocrit));
  static const std::set<std::string> in_name{"flow.capillary", "cells.viscosity_contrast",
                                             "adhesion.energy", "cells.hematocrit", "cells.count"};
  const auto ref = flat(reference);
  for (const auto& [key, value] : flat(s)) {
    if (in_name.contains(key)) continue;
    bool same = false;
    for (const auto& [rk, rv] : ref) same = same || (rk == key && rv == value);
    if (same) continue;
    std::string v = value;
    std::erase(v, '"');
    std::erase(v, '\'');
    // (appended piecewise: GCC 12 gives a false -Wrestrict on a chained operator+ here)
    name += '_';
    name += key.substr(key.find('.') + 1);
    name += v;
  }
  for (char& c : name)
    if (c == '/' || c == ' ' || c == '"' || c == '\'') c = '-';
  return name;
}

Study expand(const std::string& study_path, const std::string& profile_path, const ExtraSeeds& extra) {
  const toml::table study = parse_file(study_path);
  toml::table profile = parse_file(profile_path);
  // [replicas] and [accuracy] are the profile's only sections that are not scene keys.
  Replicas replicas;
  if (profile.contains("replicas")) {
    const toml::table* r = profile["replicas"].as_table();
    if (!r) fail(profile_path + ": replicas must be a table");
    for (auto&& [key, node] : *r)
      if (key.str() != "seeds" && key.str() != "max_seeds" && key.str() != "target_error")
        fail(profile_path + ": unknown key replicas." + std::string(key.str()));
    const auto count = [&](const char* key, int fallback) {
      if (!r->contains(key)) return fallback;
      const auto n = (*r)[key].value<std::int64_t>();
      if (!n || *n < 1 || *n > 100 || !(*r)[key].is_integer())
        fail(profile_path + ": replicas." + key + " must be an integer from 1 to 100");
      return static_cast<int>(*n);
    };
    replicas.seeds = count("seeds", 1);
    replicas.max_seeds = count("max_seeds", replicas.seeds);
    if (replicas.max_seeds < replicas.seeds) fail(profile_path + ": replicas.max_seeds is below replicas.seeds");
    if (r->contains("target_error")) {
      const auto e = (*r)["target_error"].value<double>();
      if (!e || !(*e > 0 && *e < 1)) fail(profile_path + ": replicas.target_error must be a number in (0, 1)");
      replicas.target_error = *e;
    }
    if (replicas.max_seeds > replicas.seeds && replicas.target_error == 0)
      fail(profile_path + ": replicas.max_seeds above replicas.seeds needs replicas.target_error");
    profile.erase("replicas");
  }
  // [accuracy] is the judge's (study/profile_accuracy.hpp), not the runs'.
  profile.erase("accuracy");
  // [stability] bounds each case's Re (study/stability_bound.hpp).
  StabilityBound bound;
  if (profile.contains("stability")) {
    const toml::table* t = profile["stability"].as_table();
    if (!t) fail(profile_path + ": stability must be a table");
    for (auto&& [key, node] : *t)
      if (key.str() != "max_spring_ratio" && key.str() != "adhesion_stiffness_ratio")
        fail(profile_path + ": unknown key stability." + std::string(key.str()));
    const auto positive = [&](const char* key) {
      if (!t->contains(key)) return 0.0;
      const auto x = (*t)[key].value<double>();
      if (!x || !(*x > 0) || !std::isfinite(*x)) fail(profile_path + ": stability." + key + " must be a positive number");
      return *x;
    };
    bound.max_spring_ratio = positive("max_spring_ratio");
    bound.adhesion_stiffness_ratio = positive("adhesion_stiffness_ratio");
    if (bound.adhesion_stiffness_ratio >= units::adhesion_stiffness_ratio)
      fail(profile_path + ": stability.adhesion_stiffness_ratio must be below the engine's " +
           std::to_string(static_cast<int>(units::adhesion_stiffness_ratio)) + " (it only stiffens)");
    profile.erase("stability");
  }
  int seeds = replicas.seeds;
  Study out;
  out.replicas = replicas;
  for (auto&& [key, node] : study) {
    const std::string k(key.str());
    if (k != "study" && k != "base" && k != "pinned" && k != "sweep" && k != "select" && k != "product")
      fail(study_path + ": unknown section [" + k + "] (expected study, base, pinned, sweep, select, product)");
    if (k == "product") continue;  // what the study makes: study/products.hpp
    const bool groups = k == "sweep" && node.is_array_of_tables();
    if (!node.is_table() && !groups) fail(study_path + ": " + k + " must be a table");
  }
  if (const auto* meta = study["study"].as_table()) {
    for (auto&& [key, node] : *meta) {
      const std::string k(key.str());
      if (k != "name" && k != "description" && k != "cases_of" && k != "extends" && k != "replicated" && k != "seeds" &&
          k != "figure")
        fail(study_path + ": unknown key study." + k);
      if (k == "figure") {  // the study's figure's place in the report (the Makefile reads it)
        const auto n = node.value<std::int64_t>();
        if (!node.is_integer() || !n || *n < 1 || *n > 99) fail(study_path + ": study.figure must be an integer from 1 to 99");
      } else if (k == "seeds") {
        const auto n = node.value<std::int64_t>();
        if (!node.is_integer() || !n || *n < 1 || *n > 100) fail(study_path + ": study.seeds must be an integer from 1 to 100");
      } else if (k == "replicated" ? !node.is_boolean() : !node.is_string()) {
        fail(study_path + ": study." + k + (k == "replicated" ? " must be true or false" : " must be a string"));
      }
    }
    out.name = (*meta)["name"].value_or(std::string());
    out.description = (*meta)["description"].value_or(std::string());
  }
  if (out.name.empty()) fail(study_path + ": study.name is missing");
  const auto extends = study["study"]["extends"].value<std::string>();
  if (const auto of = study["study"]["cases_of"].value<std::string>()) {
    if (*of == out.name) fail(study_path + ": cases_of names the study itself");
    if (extends) fail(study_path + ": give study.cases_of or study.extends, not both");
    if (study["study"]["seeds"]) fail(study_path + ": study.seeds belongs in the study whose cases cases_of takes");
    Study selected = select_cases(study, study_path, *of, profile_path, extra);
    selected.name = out.name;
    selected.description = out.description;
    return selected;
  }
  if (study.contains("select")) fail(study_path + ": [select] needs study.cases_of");
  out.replicated = study["study"]["replicated"].value_or(false);
  if (!out.replicated) seeds = 1;
  // A study whose observable scatters more between realisations than the profile's seeds
  // resolve asks for more (never fewer); a top-up may still go beyond them.
  if (const auto own = study["study"]["seeds"].value<std::int64_t>()) {
    if (!out.replicated) fail(study_path + ": study.seeds needs replicated = true");
    seeds = std::max(seeds, static_cast<int>(*own));
    out.replicas.seeds = seeds;
    out.replicas.max_seeds = std::max(out.replicas.max_seeds, seeds);
  }
  std::set<std::string> names;
  // A study that extends another runs that study's cases as it runs them (the same directories),
  // then the points of its own sweep that are new.
  if (extends) {
    if (*extends == out.name) fail(study_path + ": extends names the study itself");
    const std::filesystem::path other = std::filesystem::path(study_path).parent_path() / (*extends + ".toml");
    if (!std::filesystem::exists(other))
      fail(study_path + ": extends names " + *extends + ", but " + other.string() + " does not exist");
    const toml::table other_study = parse_file(other.string());
    if (other_study["study"]["cases_of"] || other_study["study"]["extends"])
      fail(study_path + ": extends must name a study with its own sweep only, and " + *extends + " has cases_of or extends itself");
    for (Case& c : expand(other.string(), profile_path, extra).cases)
      if (names.insert(c.name).second) out.cases.push_back(std::move(c));
  }

  toml::table defaults = toml::parse(units::to_toml(units::Scene{}));
  toml::table reference_table = defaults;
  overlay(reference_table, profile, profile_path);
  const units::Scene reference = units::parse_scene(text_of(reference_table), profile_path);

  toml::table base = defaults;
  if (const auto* b = study["base"].as_table()) overlay(base, *b, study_path + " [base]");
  overlay(base, profile, profile_path);
  if (const auto* p = study["pinned"].as_table()) overlay(base, *p, study_path + " [pinned]");

  // The sweep: keys "section.key" with arrays of values, expanded as a cartesian product; with
  // [[sweep]] groups, the union of each group's product (e.g. the seed's eps_bar list per Ca).
  std::vector<toml::table> groups;
  if (const auto* s = study["sweep"].as_table()) groups.push_back(*s);
  if (const auto* list = study["sweep"].as_array())
    for (auto& g : *list) groups.push_back(*g.as_table());
  if (groups.empty()) groups.emplace_back();
  // A study that sets the springs measures them: the profile's adhesion_stiffness_ratio leaves them.
  const auto names_springs = [](const toml::table* t) {
    return t && ((*t)["numerics"]["stretching"] || (*t)["numerics"]["area"] || t->contains("numerics.stretching") ||
                 t->contains("numerics.area"));
  };
  const bool study_sets_springs = names_springs(study["base"].as_table()) || names_springs(study["pinned"].as_table());
  for (const toml::table& sweep : groups) {
    const bool sets_springs = study_sets_springs || names_springs(&sweep);
    std::vector<std::pair<std::string, std::vector<const toml::node*>>> axes;
    for (auto&& [key, node] : sweep) {
      const std::string k(key.str());
      const toml::array* values = node.as_array();
      if (!values || values->empty())
        fail(study_path + ": sweep." + k + " must be a non-empty array");
      std::vector<const toml::node*> list;
      for (auto& v : *values) list.push_back(&v);
      axes.emplace_back(k, list);
    }
    std::vector<std::size_t> at(axes.size(), 0);
    while (true) {
      toml::table point = base;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const std::string& key = axes[a].first;
        const auto dot = key.find('.');
        if (dot == std::string::npos) fail(study_path + ": sweep key " + key + " must be section.key");
        toml::table* section = point[key.substr(0, dot)].as_table();
        if (!section) fail(study_path + ": sweep key " + key + " names no scene section");
        section->insert_or_assign(key.substr(dot + 1), *axes[a].second[at[a]]);
      }
      const std::string origin = study_path + " (case " + std::to_string(out.cases.size() + 1) + ")";
      units::Scene scene = units::parse_scene(text_of(point), origin);
      if (scene.cells.count && scene.cells.hematocrit > 0)
        fail(origin + ": give cells.hematocrit or cells.count, not both");
      try {
        scene = within_stability(with_adhesion_springs(scene, sets_springs ? 0 : bound.adhesion_stiffness_ratio), bound);
      } catch (const std::invalid_argument& e) {
        fail(origin + ": " + e.what());
      }
      const std::string point_name = case_name(scene, reference);
      int point_seeds = seeds;
      if (const auto more = extra.find(point_name); out.replicated && more != extra.end())
        point_seeds = std::clamp(more->second, seeds, out.replicas.max_seeds);
      for (int r = 0; r < point_seeds; ++r) {
        Case c;
        c.scene = scene;
        c.scene.cells.seed += r;
        c.replica = r;
        c.scene_text = units::to_toml(c.scene);
        c.name = case_name(c.scene, reference);
        c.point = point_name;
        if (names.insert(c.name).second) out.cases.push_back(std::move(c));
      }
      std::size_t a = 0;
      while (a < axes.size() && ++at[a] == axes[a].second.size()) at[a++] = 0;
      if (a == axes.size()) break;
    }
  }
  return out;
}

}  // namespace rbc::study
