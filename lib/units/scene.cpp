#include "units/scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace rbc::units {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

// One table's keys and how to store each; anything else in the table is refused.
using Setter = std::function<void(const toml::node&, const std::string& key)>;
using Table = std::map<std::string, Setter>;

Setter number(double& target) {
  return [&target](const toml::node& n, const std::string& key) {
    const auto v = n.value<double>();
    if (!v || !(n.is_floating_point() || n.is_integer())) fail(key + " must be a number");
    if (!std::isfinite(*v)) fail(key + " must be finite, not " + fmt::format("{}", *v));
    target = *v;
  };
}

Setter integer(std::int64_t& target) {
  return [&target](const toml::node& n, const std::string& key) {
    if (!n.is_integer()) fail(key + " must be an integer");
    target = *n.value<std::int64_t>();
  };
}

Setter optional_integer(std::optional<std::int64_t>& target) {
  return [&target](const toml::node& n, const std::string& key) {
    if (!n.is_integer()) fail(key + " must be an integer");
    target = *n.value<std::int64_t>();
  };
}

Setter text(std::string& target) {
  return [&target](const toml::node& n, const std::string& key) {
    if (!n.is_string()) fail(key + " must be a string");
    target = *n.value<std::string>();
  };
}

std::map<std::string, Table> schema(Scene& s) {
  return {
      {"channel", {{"width_um", number(s.channel.width_um)}, {"length", number(s.channel.length)}}},
      {"cells",
       {{"radius_um", number(s.cells.radius_um)},
        {"reduced_area", number(s.cells.reduced_area)},
        {"viscosity_contrast", number(s.cells.viscosity_contrast)},
        {"hematocrit", number(s.cells.hematocrit)},
        {"count", optional_integer(s.cells.count)},
        {"seed", integer(s.cells.seed)}}},
      {"flow",
       {{"kind", text(s.flow.kind)},
        {"capillary", number(s.flow.capillary)},
        {"reynolds", number(s.flow.reynolds)}}},
      {"adhesion",
       {{"energy", number(s.adhesion.energy)},
        {"sigma", number(s.adhesion.sigma)},
        {"cutoff", number(s.adhesion.cutoff)}}},
      {"numerics",
       {{"radius_lattice", number(s.numerics.radius_lattice)},
        {"collision", text(s.numerics.collision)},
        {"kernel", text(s.numerics.kernel)},
        {"tau_out", number(s.numerics.tau_out)},
        {"node_spacing", number(s.numerics.node_spacing)},
        {"stretching", number(s.numerics.stretching)},
        {"area", number(s.numerics.area)}}},
      {"run",
       {{"strain", number(s.run.strain)},
        {"output_every", number(s.run.output_every)},
        {"snapshot_every", number(s.run.snapshot_every)},
        {"field_every", number(s.run.field_every)},
        {"target_error", number(s.run.target_error)},
        {"min_strain", number(s.run.min_strain)}}},
  };
}

// Shortest round-trip decimal, kept a TOML float ("1.0", not "1").
std::string toml_float(double v) {
  std::string text = fmt::format("{}", v);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

void require(bool ok, const std::string& why) {
  if (!ok) fail(why);
}

}  // namespace

void validate(const Scene& s) {
  require(s.channel.width_um > 0, "channel.width_um must be positive");
  require(s.channel.length > 0, "channel.length (L/W) must be positive");
  require(s.cells.radius_um > 0, "cells.radius_um must be positive");
  require(s.cells.radius_um < 0.5 * s.channel.width_um,
          "cells.radius_um must be below half the channel width");
  require(s.cells.reduced_area > 0 && s.cells.reduced_area < 1,
          "cells.reduced_area must lie in (0, 1) (a polygon cannot be a circle)");
  require(s.cells.viscosity_contrast > 0, "cells.viscosity_contrast must be positive");
  require(s.cells.hematocrit >= 0 && s.cells.hematocrit < 1, "cells.hematocrit must lie in [0, 1)");
  require(!s.cells.count || *s.cells.count >= 0, "cells.count must not be negative");
  require(!(s.cells.count && s.cells.hematocrit > 0),
          "give cells.hematocrit or cells.count, not both");
  require(s.cells.seed >= 0, "cells.seed must not be negative");
  require(s.flow.kind == "channel" || s.flow.kind == "shear",
          "flow.kind must be \"channel\" or \"shear\"");
  require(s.flow.capillary > 0, "flow.capillary must be positive");
  require(s.flow.reynolds > 0, "flow.reynolds must be positive");
  require(s.adhesion.energy >= 0, "adhesion.energy must not be negative");
  require(s.adhesion.sigma > 0, "adhesion.sigma must be positive");
  require(s.adhesion.cutoff > 1, "adhesion.cutoff (r_c / sigma) must exceed 1");
  require(s.numerics.radius_lattice >= 2, "numerics.radius_lattice must be at least 2");
  require(s.numerics.collision == "bgk" || s.numerics.collision == "trt",
          "numerics.collision must be \"bgk\" or \"trt\"");
  require(s.numerics.kernel == "peskin4" || s.numerics.kernel == "peskin3" ||
              s.numerics.kernel == "peskin2",
          "numerics.kernel must be \"peskin4\", \"peskin3\" or \"peskin2\"");
  require(s.numerics.tau_out > 0.5, "numerics.tau_out must exceed 1/2 (positive viscosity)");
  require(s.numerics.node_spacing > 0, "numerics.node_spacing must be positive");
  require(s.numerics.stretching > 0, "numerics.stretching must be positive");
  require(s.numerics.area > 0, "numerics.area must be positive");
  require(s.run.strain > 0, "run.strain must be positive");
  require(s.run.output_every > 0 && s.run.output_every <= s.run.strain,
          "run.output_every must be positive and at most run.strain");
  require(s.run.snapshot_every > 0, "run.snapshot_every must be positive");
  require(s.run.field_every >= 0, "run.field_every must not be negative (0: no field snapshots)");
  require(s.run.target_error >= 0 && s.run.target_error < 1,
          "run.target_error (relative standard error of flux_ratio) must lie in [0, 1)");
  require(s.run.min_strain >= 0 && s.run.min_strain <= s.run.strain,
          "run.min_strain must lie in [0, run.strain]");
  require(s.run.target_error == 0 ||
              (s.flow.kind == "channel" && (s.cells.hematocrit > 0 || s.cells.count.value_or(0) > 0)),
          "run.target_error needs cells in the channel flow (it stops on the error of flux_ratio)");
}

Scene parse_scene(const std::string& toml_text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    fail(fmt::format("{}:{}:{}: malformed TOML: {}", origin, where.line, where.column,
                     e.description()));
  }
  Scene scene;
  auto tables = schema(scene);
  for (auto&& [name, node] : root) {
    const std::string section(name.str());
    const auto known = tables.find(section);
    if (known == tables.end()) fail(origin + ": unknown section [" + section + "]");
    const toml::table* table = node.as_table();
    if (!table) fail(origin + ": " + section + " must be a table");
    for (auto&& [key_name, value] : *table) {
      const std::string key = section + "." + std::string(key_name.str());
      const auto setter = known->second.find(std::string(key_name.str()));
      if (setter == known->second.end()) fail(origin + ": unknown key " + key);
      try {
        setter->second(value, key);
      } catch (const std::invalid_argument& e) {
        fail(origin + ": " + e.what());
      }
    }
  }
  try {
    validate(scene);
  } catch (const std::invalid_argument& e) {
    fail(origin + ": " + e.what());
  }
  return scene;
}

Scene read_scene_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot read scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

std::string to_toml(const Scene& s) {
  std::string out;
  const auto line = [&out](std::string_view key, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
      out += fmt::format("{} = \"{}\"\n", key, value);
    else if constexpr (std::is_floating_point_v<std::decay_t<decltype(value)>>)
      out += fmt::format("{} = {}\n", key, toml_float(value));
    else
      out += fmt::format("{} = {}\n", key, value);
  };
  out += "[channel]\n";
  line("width_um", s.channel.width_um);
  line("length", s.channel.length);
  out += "\n[cells]\n";
  line("radius_um", s.cells.radius_um);
  line("reduced_area", s.cells.reduced_area);
  line("viscosity_contrast", s.cells.viscosity_contrast);
  if (s.cells.count)
    line("count", *s.cells.count);
  else
    line("hematocrit", s.cells.hematocrit);
  line("seed", s.cells.seed);
  out += "\n[flow]\n";
  line("kind", s.flow.kind);
  line("capillary", s.flow.capillary);
  line("reynolds", s.flow.reynolds);
  out += "\n[adhesion]\n";
  line("energy", s.adhesion.energy);
  line("sigma", s.adhesion.sigma);
  line("cutoff", s.adhesion.cutoff);
  out += "\n[numerics]\n";
  line("radius_lattice", s.numerics.radius_lattice);
  line("collision", s.numerics.collision);
  line("kernel", s.numerics.kernel);
  line("tau_out", s.numerics.tau_out);
  line("node_spacing", s.numerics.node_spacing);
  line("stretching", s.numerics.stretching);
  line("area", s.numerics.area);
  out += "\n[run]\n";
  line("strain", s.run.strain);
  line("output_every", s.run.output_every);
  line("snapshot_every", s.run.snapshot_every);
  line("field_every", s.run.field_every);
  line("target_error", s.run.target_error);
  line("min_strain", s.run.min_strain);
  return out;
}

}  // namespace rbc::units
