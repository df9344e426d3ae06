#include "run/average.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/block_average.hpp"
#include "analysis/steady_state.hpp"
#include "suspension/channel.hpp"

namespace rbc::run {
namespace {

using nlohmann::json;

json estimate(const analysis::Estimate& e) { return {{"mean", e.mean}, {"stderr", e.stderr_}}; }

}  // namespace

json average(const io::RawSeries& raw, const AverageOptions& options) {
  const units::Scene& scene = raw.header.scene;
  const units::LatticeParameters& p = raw.header.parameters;
  const std::size_t n = raw.rows();
  if (n < 8) throw std::invalid_argument(fmt::format("only {} samples: too few to average", n));

  std::size_t first = 0;
  if (options.steady_from) {
    first = static_cast<std::size_t>(
        std::lower_bound(raw.strain.begin(), raw.strain.end(), *options.steady_from) -
        raw.strain.begin());
  } else {
    first = analysis::mser_truncation(raw.mean_velocity);
  }
  if (n - first < 8)
    throw std::invalid_argument(fmt::format("steady part has {} samples: too few", n - first));
  const auto steady = [&](const std::vector<double>& v) {
    return std::span<const double>(v).subspan(first);
  };

  // Suspension flux P_c = <u_x> W against the exact cell-free flux P0 on the same lattice.
  const analysis::Estimate flow = analysis::block_average(steady(raw.mean_velocity));
  const double cell_free = suspension::cell_free_mean_velocity(scene, p);
  const analysis::Estimate relative_viscosity{
      cell_free / flow.mean, cell_free * flow.stderr_ / (flow.mean * flow.mean)};

  const std::size_t ny = static_cast<std::size_t>(p.ny);
  json y = json::array(), u = json::array(), u_err = json::array(), phi = json::array();
  for (std::size_t j = 0; j < ny; ++j) {
    std::vector<double> column;
    for (std::size_t r = first; r < n; ++r) column.push_back(raw.velocity_profile[r * ny + j]);
    const analysis::Estimate e = analysis::block_average(column);
    y.push_back((static_cast<double>(j) + 0.5) / p.ny);
    u.push_back(e.mean / p.max_velocity);
    u_err.push_back(e.stderr_ / p.max_velocity);
    phi.push_back(0.0);  // no cells in this build
  }

  const double mass0 = raw.mass.front();
  double mass_drift = 0.0;
  for (const double m : raw.mass) mass_drift = std::max(mass_drift, std::abs(m - mass0) / mass0);

  json avg;
  avg["case"] = {{"capillary", scene.flow.capillary},
                 {"viscosity_contrast", scene.cells.viscosity_contrast},
                 {"adhesion_energy", scene.adhesion.energy},
                 {"reynolds", scene.flow.reynolds},
                 {"radius_lattice", p.radius},
                 {"width", p.ny},
                 {"length", p.nx},
                 {"collision", scene.numerics.collision},
                 {"tau_out", p.tau_out}};
  avg["hematocrit"] = p.hematocrit;
  avg["cells"] = p.cells;
  avg["steady_from"] = raw.strain[first];
  avg["samples"] = n - first;
  avg["strain"] = raw.strain.back();
  // Without cells there is no cell flux; cell velocity and [eta] are undefined (null).
  avg["flux_ratio"] = estimate({0.0, 0.0});
  avg["cell_velocity"] = nullptr;
  avg["relative_viscosity"] = estimate(relative_viscosity);
  avg["normalized_viscosity"] = nullptr;
  avg["suspension_flux"] = estimate({flow.mean * p.ny, flow.stderr_ * p.ny});
  avg["cell_free_flux"] = cell_free * p.ny;
  avg["concentration_profile"] = {{"y", y}, {"phi", phi}};
  avg["velocity_profile"] = {{"y", y}, {"u", u}, {"stderr", u_err}, {"scale", "u_x / u_m"}};
  avg["aggregation"] = {{"clusters", 0}, {"mean_cluster_size", nullptr},
                        {"aggregated_fraction", nullptr}, {"breakups_per_strain", nullptr}};
  avg["quality"] = {{"area_drift", 0.0},
                    {"perimeter_drift", 0.0},
                    {"max_mach", *std::max_element(raw.max_mach.begin(), raw.max_mach.end())},
                    {"mass_drift", mass_drift}};
  return avg;
}

void check_average(const json& avg, const std::string& origin) {
  for (const char* key : {"case", "hematocrit", "cells", "steady_from", "flux_ratio",
                          "cell_velocity", "relative_viscosity", "normalized_viscosity",
                          "concentration_profile", "velocity_profile", "aggregation", "quality"})
    if (!avg.contains(key)) throw std::invalid_argument(origin + ": avg.json lacks \"" + key + "\"");
  for (const char* key : {"y", "u", "stderr"})
    if (!avg["velocity_profile"].contains(key) || !avg["velocity_profile"][key].is_array())
      throw std::invalid_argument(origin + ": velocity_profile lacks \"" + key + "\"");
}

}  // namespace rbc::run
