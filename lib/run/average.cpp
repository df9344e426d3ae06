#include "run/average.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "analysis/block_average.hpp"
#include "analysis/steady_state.hpp"
#include "observe/clusters.hpp"
#include "suspension/channel.hpp"

namespace rbc::run {
namespace {

results::Estimate estimate(const analysis::Estimate& e) { return {e.mean, e.stderr_, std::nullopt}; }

// Per-sample mean over cells of a rows x cells series.
std::vector<double> cell_mean(const std::vector<double>& v, std::size_t rows, std::size_t cells) {
  std::vector<double> m(rows, 0.0);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cells; ++c) m[r] += v[r * cells + c] / static_cast<double>(cells);
  return m;
}

// Inclination folded into (-pi/2, pi/2]: the angle of a tank-treading cell; meaningless for a
// tumbling one, whose unwrapped angle turns steadily instead (see angle_rate).
double folded(double angle) { return angle - std::numbers::pi * std::round(angle / std::numbers::pi); }

// Least-squares slope of y against x.
double slope(std::span<const double> x, std::span<const double> y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

}  // namespace

results::Case case_of(const units::Scene& scene, const units::LatticeParameters& p) {
  return {scene.flow.capillary, scene.cells.viscosity_contrast, scene.adhesion.energy,
          scene.flow.reynolds,  p.radius,  p.ny,  p.nx,  scene.numerics.collision,
          scene.numerics.kernel, p.tau_out, scene.cells.seed, scene.run.strain};
}

results::Average average(const io::RawSeries& raw, const AverageOptions& options) {
  const units::Scene& scene = raw.header.scene;
  const units::LatticeParameters& p = raw.header.parameters;
  const std::size_t n = raw.rows();
  if (n < 8) throw std::invalid_argument(fmt::format("only {} samples: too few to average", n));

  const std::size_t cells = raw.cells();
  const bool shear = scene.flow.kind == "shear";
  const std::vector<double> cell_vx = cell_mean(raw.cell_vx, n, cells);
  std::vector<double> inclination(n, 0.0);
  for (std::size_t r = 0; r < n && cells > 0; ++r)
    for (std::size_t c = 0; c < cells; ++c)
      inclination[r] += folded(raw.cell_angle[r * cells + c]) / static_cast<double>(cells);

  // The steady state starts where the slowest of the flux, the cells' velocity (channel) or
  // the cells' inclination (shear) has settled.
  std::size_t first = 0;
  if (options.steady_from) {
    first = static_cast<std::size_t>(
        std::lower_bound(raw.strain.begin(), raw.strain.end(), *options.steady_from) -
        raw.strain.begin());
  } else {
    first = analysis::steady_start(raw.mean_velocity,
                                   cells == 0 ? std::span<const double>{} : shear ? inclination : cell_vx);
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
  results::Profile velocity, concentration;
  for (std::size_t j = 0; j < ny; ++j) {
    std::vector<double> column, covered;
    for (std::size_t r = first; r < n; ++r) {
      column.push_back(raw.velocity_profile[r * ny + j]);
      covered.push_back(cells > 0 ? raw.concentration_profile[r * ny + j] : 0.0);
    }
    const analysis::Estimate e = analysis::block_average(column);
    const analysis::Estimate c = analysis::block_average(covered);
    const double y = (static_cast<double>(j) + 0.5) / p.ny;
    velocity.y.push_back(y);
    velocity.value.push_back(e.mean / p.max_velocity);
    velocity.stderr_.push_back(e.stderr_ / p.max_velocity);
    concentration.y.push_back(y);
    concentration.value.push_back(c.mean);
    concentration.stderr_.push_back(c.stderr_);
  }

  const double mass0 = raw.mass.front();
  double mass_drift = 0.0;
  for (const double m : raw.mass) mass_drift = std::max(mass_drift, std::abs(m - mass0) / mass0);

  results::Average avg;
  avg.case_ = case_of(scene, p);
  avg.hematocrit = p.hematocrit;
  avg.cells = p.cells;
  avg.flow = scene.flow.kind;
  avg.steady_from = raw.strain[first];
  avg.samples = static_cast<long>(n - first);
  avg.strain = raw.strain.back();
  // What the run cost (none for runs that did not record it).
  if (std::isfinite(raw.wall_seconds))
    avg.cost = results::Cost{raw.wall_seconds, raw.cpu_seconds, raw.threads,
                             static_cast<double>(raw.step.back()) * p.nx * p.ny, raw.populations};
  if (!shear) {  // in shear there is no flux to normalise: the channel observables are undefined
    avg.flux_ratio = results::Estimate{};
    avg.relative_viscosity = estimate(relative_viscosity);
    avg.suspension_flux = estimate({flow.mean * p.ny, flow.stderr_ * p.ny});
    avg.cell_free_flux = cell_free * p.ny;
  }
  long flux_blocks = 0;
  if (cells > 0) {
    if (!shear) {
      // Qc/Q0 = phi <v_c> / ubar0 (centroid form) with ubar0 = P0/W, and
      // [eta] = (eta_eff/eta0 - 1)/phi.
      const analysis::Blocked blocked = analysis::block_average_with_blocks(steady(cell_vx));
      const analysis::Estimate v = blocked.estimate;
      // Fewer than min_stopping_blocks blocks at the blocking plateau: the steady part is
      // not yet many correlation times long and the errors are lower bounds.
      flux_blocks = blocked.blocks;
      avg.cell_velocity = estimate({v.mean / cell_free, v.stderr_ / cell_free});
      avg.flux_ratio = estimate({p.hematocrit * v.mean / cell_free, p.hematocrit * v.stderr_ / cell_free});
      avg.normalized_viscosity = estimate(
          {(relative_viscosity.mean - 1.0) / p.hematocrit, relative_viscosity.stderr_ / p.hematocrit});
      // The same flux by counting: N' net centroid crossings of x = 0 per step carry N' A
      // cell area per step, Qc/Q0 = N' A / (ubar0 W) with A = phi L W / n; identical in the
      // mean to the centroid form (each cell crosses at rate v_c/L), noisier by the counting.
      std::vector<double> increments;
      for (std::size_t r = first + 1; r < n; ++r) increments.push_back(raw.crossings[r] - raw.crossings[r - 1]);
      const double per_row_strain = (raw.strain.back() - raw.strain[first]) / static_cast<double>(n - 1 - first);
      const double scale = p.hematocrit * p.nx /
                           (static_cast<double>(cells) * cell_free * per_row_strain * p.steps_per_strain);
      const analysis::Estimate counted = analysis::block_average(increments);
      avg.flux_ratio_crossings = estimate({counted.mean * scale, counted.stderr_ * scale});
    }
    // Single-cell dynamics, averaged over cells: the inclination of a tank-treading cell, and
    // the rates (per strain unit) at which the long axis and the membrane (node 0) turn; a
    // tumbling cell's axis turns at a rate comparable to the membrane's, a tank-treading one's
    // not at all.
    const std::vector<double> angle = cell_mean(raw.cell_angle, n, cells);
    const std::vector<double> phase = cell_mean(raw.cell_phase, n, cells);
    const analysis::Estimate incl = analysis::block_average(steady(inclination));
    const std::vector<double> lateral = cell_mean(raw.cell_y, n, cells);
    const analysis::Estimate y_c = analysis::block_average(steady(lateral));
    avg.dynamics = results::Dynamics{estimate(incl), slope(steady(raw.strain), steady(angle)),
                                     slope(steady(raw.strain), steady(phase)),
                                     estimate({y_c.mean / p.ny, y_c.stderr_ / p.ny})};
  }
  avg.concentration_profile = std::move(concentration);
  avg.velocity_profile = std::move(velocity);
  // Aggregates (observe/clusters.hpp: membranes within 1.5 sigma); break-ups per strain unit
  // over the steady part.
  avg.aggregation.threshold_sigma = observe::cluster_threshold;
  if (cells > 0) {
    double events = 0.0;
    for (std::size_t r = first + 1; r < n; ++r) events += raw.breakups[r];
    const double span = raw.strain.back() - raw.strain[first];
    avg.aggregation.clusters = estimate(analysis::block_average(steady(raw.clusters)));
    avg.aggregation.mean_cluster_size = estimate(analysis::block_average(steady(raw.mean_cluster_size)));
    avg.aggregation.aggregated_fraction = estimate(analysis::block_average(steady(raw.aggregated_fraction)));
    avg.aggregation.breakups_per_strain = span > 0 ? events / span : 0.0;
    // The steady part's two halves (whether the aggregates have reached a plateau before the
    // run ends): the mean cluster size and the break-up rate of each.
    const std::size_t mid = first + (n - first) / 2;
    const auto half = [&](std::size_t from, std::size_t to) {
      double size = 0, count = 0;
      for (std::size_t r = from; r < to; ++r) size += raw.mean_cluster_size[r] / static_cast<double>(to - from);
      for (std::size_t r = from + 1; r < to; ++r) count += raw.breakups[r];
      const double strain = raw.strain[to - 1] - raw.strain[from];
      return std::pair{size, strain > 0 ? count / strain : 0.0};
    };
    if (mid > first + 1 && n > mid + 1) {
      const auto [size1, rate1] = half(first, mid);
      const auto [size2, rate2] = half(mid, n);
      avg.aggregation.halves = results::Halves{{raw.strain[first], raw.strain[mid]}, {size1, size2}, {rate1, rate2}};
    }
  }
  const auto largest = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  avg.quality = {largest(raw.area_drift), largest(raw.perimeter_drift),
                 *std::max_element(raw.max_mach.begin(), raw.max_mach.end()), mass_drift, flux_blocks,
                 flux_blocks >= min_stopping_blocks};
  return avg;
}

double flux_ratio_relative_error(std::span<const double> mean_velocity,
                                 std::span<const double> cell_velocity) {
  const std::size_t first = analysis::steady_start(mean_velocity, cell_velocity);
  // At least three blocking levels below one of min_stopping_blocks, to see a plateau at all.
  if (cell_velocity.size() < first + 8 * min_stopping_blocks) return std::numeric_limits<double>::infinity();
  const analysis::Blocked v = analysis::block_average_with_blocks(cell_velocity.subspan(first));
  if (v.blocks < min_stopping_blocks) return std::numeric_limits<double>::infinity();
  return v.estimate.stderr_ / std::abs(v.estimate.mean);
}

}  // namespace rbc::run
