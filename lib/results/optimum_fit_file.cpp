#include "results/optimum_fit_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/json_file.hpp"
#include "io/remake_hint.hpp"
#include "results/average_file.hpp"
#include "results/json_reader.hpp"

namespace rbc::results {
namespace {

constexpr OptimumKind kinds[] = {OptimumKind::optimal_hematocrit, OptimumKind::optimal_adhesion,
                                 OptimumKind::minimal_viscosity};

std::optional<OptimumKind> kind_of(const std::string& name) {
  for (const OptimumKind k : kinds)
    if (kind_name(k) == name) return k;
  return std::nullopt;
}

json optional_estimate(const std::optional<Estimate>& e) { return e ? to_json(*e) : json(nullptr); }

// Degrees of freedom: null where infinite (JSON has no infinity), and read back so.
json dof_json(double dof) { return std::isfinite(dof) ? json(dof) : json(nullptr); }
double dof_of(const Reader& r, const char* key) {
  return r.optional_number(key).value_or(std::numeric_limits<double>::infinity());
}

// A group's case: the full case of version 1's files, without the keys the fit spans.
GroupCase group_case(const Reader& c, bool spans_adhesion) {
  GroupCase k;
  k.spans_adhesion = spans_adhesion;
  k.case_ = {c.number("capillary"), c.number("viscosity_contrast"),
             spans_adhesion ? 0.0 : c.number("adhesion_energy"), spans_adhesion ? 0.0 : c.number("reynolds"),
             c.number("radius_lattice"), c.integer("width"), c.integer("length"), c.text("collision"),
             c.text("kernel"), c.number("tau_out"), 0, c.number("strain")};
  k.hematocrit = c.optional_number("hematocrit");
  return k;
}

}  // namespace

std::string kind_name(OptimumKind kind) {
  switch (kind) {
    case OptimumKind::optimal_hematocrit: return "optimal_hematocrit";
    case OptimumKind::optimal_adhesion: return "optimal_adhesion";
    case OptimumKind::minimal_viscosity: return "minimal_viscosity";
  }
  return "";
}

std::pair<std::string, std::string> variable_and_value(OptimumKind kind) {
  switch (kind) {
    case OptimumKind::optimal_hematocrit: return {"phi", "flux_ratio"};
    case OptimumKind::optimal_adhesion: return {"adhesion_energy", "max_flux_ratio"};
    case OptimumKind::minimal_viscosity: return {"adhesion_energy", "normalized_viscosity"};
  }
  return {};
}

json to_json(const GroupCase& key) {
  json c = to_json(key.case_);
  c.erase("seed");
  if (key.spans_adhesion) {
    c.erase("adhesion_energy");
    c.erase("reynolds");
  }
  if (key.hematocrit) c["hematocrit"] = *key.hematocrit;
  return c;
}

std::string group_name(const GroupCase& key) {
  const Case& c = key.case_;
  std::string name = fmt::format("Ca {:g}, lambda {:g}", c.capillary, c.viscosity_contrast);
  if (!key.spans_adhesion) name += fmt::format(", eps_bar {:g}", c.adhesion_energy);
  if (key.hematocrit) name += fmt::format(", phi {:.3g}", *key.hematocrit);
  return name;
}

json to_json(const OptimumFit& fit) {
  const auto [variable, value] = variable_and_value(fit.kind);
  json groups = json::array();
  for (const FitGroup& g : fit.groups) {
    json data = json::array();
    for (const FitPoint& p : g.data) {
      json d{{variable, p.x}, {value, p.y}, {"stderr", p.stderr_}};
      if (!p.seeds.empty()) d["seeds"] = p.seeds;
      if (p.replica_sd) d["replica_sd"] = *p.replica_sd;
      d["dof"] = dof_json(p.dof);
      data.push_back(d);
    }
    json j{{"case", to_json(g.key)},
           {"points", g.data.size()},
           {"data", data},
           {"shape", g.shape},
           {variable + "_star", optional_estimate(g.star)},
           {value + "_extreme", optional_estimate(g.extreme)}};
    if (g.star) j[variable + "_star_dof"] = dof_json(g.star_dof);
    if (g.extreme) j[value + "_extreme_dof"] = dof_json(g.extreme_dof);
    j[variable + "_data_star"] = optional_estimate(g.data_star);
    j[value + "_data_extreme"] = optional_estimate(g.data_extreme);
    if (g.data_star) j[variable + "_data_star_dof"] = dof_json(g.data_star_dof);
    if (g.data_extreme) j[value + "_data_extreme_dof"] = dof_json(g.data_extreme_dof);
    if (!g.coefficients.empty()) j["coefficients"] = g.coefficients;
    if (g.chi2_per_dof) j["chi2_per_dof"] = *g.chi2_per_dof;
    groups.push_back(j);
  }
  json j{{"schema", fit_schema}, {"fit", kind_name(fit.kind)}, {"model", fit.model}, {"groups", groups}};
  if (!fit.incomplete.empty()) {
    json cut = json::array();
    for (const IncompleteGroup& g : fit.incomplete) cut.push_back({{"case", to_json(g.key)}, {"why", g.why}});
    j["incomplete"] = cut;
  }
  if (!fit.inputs.empty()) j["inputs"] = fit.inputs;
  if (!fit.provenance.version.empty())
    j["provenance"] = {{"version", fit.provenance.version}, {"command", fit.provenance.command},
                       {"date", fit.provenance.date}};
  return j;
}

std::optional<double> parameter(const GroupCase& key, const std::string& name) {
  if (name == "hematocrit") return key.hematocrit;
  if (key.spans_adhesion && (name == "adhesion_energy" || name == "reynolds")) return std::nullopt;
  Average a;
  a.case_ = key.case_;
  return results::parameter(a, name);
}

bool is_optimum_fit(const json& j) {
  return j.is_object() && j.contains("fit") && j["fit"].is_string() && kind_of(j["fit"].get<std::string>());
}

OptimumFit optimum_fit_from_json(const json& j, const std::string& origin) {
  if (!is_optimum_fit(j)) throw std::invalid_argument(origin + ": not a fit of the optima (rbc-fit hematocrit, adhesion or viscosity)");
  const Reader r(j, origin, "fit file");
  r.require_schema(fit_schema, "rbc-fit");
  OptimumFit fit;
  fit.kind = *kind_of(r.text("fit"));
  fit.model = r.has("model") ? r.text("model") : "";
  const auto [variable, value] = variable_and_value(fit.kind);
  const bool spans_adhesion = fit.kind != OptimumKind::optimal_hematocrit;
  const json& groups = j.contains("groups") ? j["groups"] : json();
  if (!groups.is_array()) throw std::invalid_argument(origin + ": fit file lacks \"groups\"");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Reader g(groups[i], origin, "fit file", fmt::format("groups.{}.", i));
    FitGroup out;
    out.key = group_case(g.at("case"), spans_adhesion);
    const json& data = groups[i].contains("data") ? groups[i]["data"] : json();
    if (!data.is_array()) throw std::invalid_argument(fmt::format("{}: fit file lacks \"groups.{}.data\"", origin, i));
    for (std::size_t k = 0; k < data.size(); ++k) {
      const Reader d(data[k], origin, "fit file", fmt::format("groups.{}.data.{}.", i, k));
      FitPoint p{d.number(variable.c_str()), d.number(value.c_str()), d.number("stderr"), {}, d.optional_number("replica_sd")};
      if (d.has("seeds"))
        for (const double s : d.numbers("seeds")) p.seeds.push_back(static_cast<long>(s));
      p.dof = dof_of(d, "dof");
      out.data.push_back(std::move(p));
    }
    out.shape = g.text("shape");
    if (g.has("coefficients")) out.coefficients = g.numbers("coefficients");
    out.chi2_per_dof = g.optional_number("chi2_per_dof");
    out.star = g.optional_estimate((variable + "_star").c_str());
    out.extreme = g.optional_estimate((value + "_extreme").c_str());
    out.star_dof = dof_of(g, (variable + "_star_dof").c_str());
    out.extreme_dof = dof_of(g, (value + "_extreme_dof").c_str());
    out.data_star = g.optional_estimate((variable + "_data_star").c_str());
    out.data_extreme = g.optional_estimate((value + "_data_extreme").c_str());
    out.data_star_dof = dof_of(g, (variable + "_data_star_dof").c_str());
    out.data_extreme_dof = dof_of(g, (value + "_data_extreme_dof").c_str());
    fit.groups.push_back(std::move(out));
  }
  if (j.contains("incomplete")) {
    if (!j["incomplete"].is_array()) throw std::invalid_argument(origin + ": \"incomplete\" is not a list");
    for (std::size_t i = 0; i < j["incomplete"].size(); ++i) {
      const Reader g(j["incomplete"][i], origin, "fit file", fmt::format("incomplete.{}.", i));
      fit.incomplete.push_back({group_case(g.at("case"), spans_adhesion), g.text("why")});
    }
  }
  if (j.contains("inputs")) {
    if (!j["inputs"].is_array()) throw std::invalid_argument(origin + ": \"inputs\" is not a list");
    for (const json& in : j["inputs"]) {
      if (!in.is_string()) throw std::invalid_argument(origin + ": \"inputs\" holds a non-string");
      fit.inputs.push_back(in.get<std::string>());
    }
  }
  if (r.has("provenance")) {
    const Reader p = r.at("provenance");
    fit.provenance = {p.text("version"), p.text("command"), p.text("date")};
  }
  return fit;
}

OptimumFit read_optimum_fit(const std::string& path, OptimumKind kind) {
  return io::with_remake_hint(path, [&] {
    const json j = io::read_json_file(path);
    if (!j.is_object() || !j.contains("fit") || j["fit"] != kind_name(kind))
      throw std::invalid_argument(path + ": not an rbc-fit output of kind " + kind_name(kind));
    return optimum_fit_from_json(j, path);
  });
}

}  // namespace rbc::results
