// rbc-average on a synthetic run with known answers: cells whose velocities fluctuate (AR(1))
// about a known mean, their unwrapped centroids integrated from those velocities, crossings of
// x = 0 counted from the centroids as rbc-simulate counts them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "run/average.hpp"
#include "suspension/channel.hpp"

namespace rbc::run {
namespace {

io::RawSeries synthetic_run(double mean_speed, unsigned seed) {
  io::RawSeries raw;
  raw.header.scene_text = "[cells]\ncount = 4\n";
  raw.header.scene = units::parse_scene(raw.header.scene_text, "synthetic");
  raw.header.parameters = units::derive(raw.header.scene);
  const units::LatticeParameters& p = raw.header.parameters;
  const std::size_t rows = 4000, cells = 4, ny = static_cast<std::size_t>(p.ny);
  const double every = 0.05, steps = every * p.steps_per_strain;
  const double free = suspension::cell_free_mean_velocity(raw.header.scene, p);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(cells), dv(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c) x[c] = p.nx * (0.1 + 0.2 * static_cast<double>(c));
  double crossed = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    raw.step.push_back(static_cast<double>(r) * steps);
    raw.strain.push_back(static_cast<double>(r) * every);
    raw.mean_velocity.push_back(0.8 * free * (1.0 + 0.01 * noise(rng)));
    raw.mass.push_back(1.0);
    raw.max_mach.push_back(0.01);
    raw.velocity_profile.insert(raw.velocity_profile.end(), ny, free);
    raw.concentration_profile.insert(raw.concentration_profile.end(), ny, 0.1);
    for (std::size_t c = 0; c < cells; ++c) {
      dv[c] = 0.9 * dv[c] + 0.1 * noise(rng);  // correlation time ~10 rows
      const double v = mean_speed * free * (1.0 + dv[c]);
      if (r > 0) {
        const double before = x[c];
        x[c] += v * steps;
        crossed += std::floor(x[c] / p.nx) - std::floor(before / p.nx);
      }
      raw.cell_x.push_back(x[c]);
      raw.cell_y.push_back(0.5 * p.ny);
      raw.cell_vx.push_back(v);
      for (auto* v0 : {&raw.cell_vy, &raw.cell_angle, &raw.cell_phase}) v0->push_back(0.0);
    }
    raw.crossings.push_back(crossed);
    for (auto* v0 : {&raw.area_drift, &raw.perimeter_drift, &raw.breakups}) v0->push_back(0.0);
    raw.clusters.push_back(4.0);
    raw.aggregated_fraction.push_back(0.0);
    raw.mean_cluster_size.push_back(1.0);
  }
  return raw;
}

TEST(Average, FluxByCountingCrossingsAgreesWithTheCentroidForm) {
  const io::RawSeries raw = synthetic_run(1.2, 11);
  const results::Average avg = average(raw, {});
  const double phi = raw.header.parameters.hematocrit;
  const double centroid = avg.flux_ratio->mean;
  const double counted = avg.flux_ratio_crossings->mean;
  const double e1 = avg.flux_ratio->stderr_;
  const double e2 = avg.flux_ratio_crossings->stderr_;
  EXPECT_NEAR(centroid, phi * 1.2, 4 * e1);  // the known mean velocity
  EXPECT_GT(e1, 0.0);
  EXPECT_GT(e2, 0.0);
  EXPECT_NEAR(counted, centroid, 2 * std::hypot(e1, e2));
  EXPECT_NEAR(avg.relative_viscosity->mean, 1.0 / 0.8, 0.01);
}

TEST(Average, SteadyStartCanBeOverridden) {
  const io::RawSeries raw = synthetic_run(1.0, 12);
  AverageOptions options;
  options.steady_from = 50.0;
  const results::Average avg = average(raw, options);
  EXPECT_DOUBLE_EQ(avg.steady_from, 50.0);
  EXPECT_EQ(avg.samples, 3000);
}

// The stopping rule of rbc-simulate: on a stationary AR(1) cell velocity (correlation time 10
// rows) its relative error is the exact one within 25 %; on a series still drifting (no
// blocking plateau) it refuses to give a finite error, so a run does not stop on an error that
// is underestimated.
TEST(Average, StoppingErrorIsTheBlockingErrorOnceItCanBeTrusted) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double phi = 0.9, n = 1 << 14;
  std::vector<double> v, flux(static_cast<std::size_t>(n), 1.0);
  double x = 0.0;
  for (std::size_t i = 0; i < flux.size(); ++i) {
    x = phi * x + noise(rng);
    v.push_back(10.0 + x);
  }
  const double exact = std::sqrt(1.0 / (1.0 - phi * phi) * (1.0 + phi) / (1.0 - phi) / n) / 10.0;
  EXPECT_NEAR(flux_ratio_relative_error(flux, v) / exact, 1.0, 0.25);
  std::vector<double> drifting(4096);
  for (std::size_t i = 0; i < drifting.size(); ++i)
    drifting[i] = 10.0 + std::sin(static_cast<double>(i) / 700.0) + 0.01 * noise(rng);
  EXPECT_TRUE(std::isinf(flux_ratio_relative_error(std::vector<double>(4096, 1.0), drifting)));
}

}  // namespace
}  // namespace rbc::run
