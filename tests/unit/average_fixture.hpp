#pragma once
// Averages for tests: a test names the fields it is about as avg.json would hold them, and the
// rest come from a complete, plausible channel run, so that each average passes the reader
// (results/average_file.hpp) the stages use.
#include <nlohmann/json.hpp>
#include <vector>

#include "results/average_file.hpp"

namespace rbc::testing {

/// A complete avg.json of a channel run with cells.
inline nlohmann::json complete_average_json() {
  using nlohmann::json;
  return {{"case", {{"capillary", 25.0}, {"viscosity_contrast", 1.0}, {"adhesion_energy", 0.0},
                    {"reynolds", 1.0}, {"radius_lattice", 8.0}, {"width", 60}, {"length", 240},
                    {"collision", "trt"}, {"kernel", "peskin4"}, {"tau_out", 1.0}, {"seed", 1},
                    {"strain", 50.0}}},
          {"hematocrit", 0.3},
          {"cells", 10},
          {"flow", "channel"},
          {"steady_from", 10.0},
          {"samples", 800},
          {"strain", 50.0},
          {"cost", {{"wall_seconds", 1.0}, {"cpu_seconds", 1.0}, {"threads", 1.0}, {"lattice_updates", 1.0}}},
          {"flux_ratio", {{"mean", 0.2}, {"stderr", 0.001}}},
          {"cell_velocity", {{"mean", 0.67}, {"stderr", 0.003}}},
          {"flux_ratio_crossings", nullptr},
          {"relative_viscosity", {{"mean", 1.6}, {"stderr", 0.002}}},
          {"normalized_viscosity", {{"mean", 2.0}, {"stderr", 0.007}}},
          {"suspension_flux", nullptr},
          {"cell_free_flux", nullptr},
          {"dynamics", nullptr},
          {"concentration_profile", {{"y", {0.25, 0.75}}, {"phi", {0.3, 0.3}}, {"stderr", {0.0, 0.0}}}},
          {"velocity_profile", {{"y", {0.25, 0.75}}, {"u", {0.75, 0.75}}, {"stderr", {0.0, 0.0}}}},
          {"aggregation", {{"clusters", nullptr}, {"mean_cluster_size", nullptr}, {"aggregated_fraction", nullptr},
                           {"breakups_per_strain", 0.0}, {"threshold_sigma", 1.5}}},
          {"quality", {{"area_drift", 0.0}, {"perimeter_drift", 0.0}, {"max_mach", 0.0}, {"mass_drift", 0.0},
                       {"flux_error_blocks", 20}, {"flux_error_trusted", true}}}};
}

/// `fields` laid over the complete average: objects merge key by key, anything else (null
/// included) replaces.
inline nlohmann::json with_fields(nlohmann::json base, const nlohmann::json& fields) {
  for (const auto& [key, value] : fields.items()) {
    if (value.is_object() && base.contains(key) && base[key].is_object()) base[key] = with_fields(base[key], value);
    else base[key] = value;
  }
  return base;
}

inline nlohmann::json average_json(const nlohmann::json& fields) { return with_fields(complete_average_json(), fields); }

inline results::Average average(const nlohmann::json& fields) {
  return results::average_from_json(average_json(fields), "test average");
}

inline std::vector<results::Average> averages(const std::vector<nlohmann::json>& fields) {
  std::vector<results::Average> out;
  for (const auto& f : fields) out.push_back(average(f));
  return out;
}

}  // namespace rbc::testing
