// Dense suspensions stay sound (issue 4): phi = 0.46, Ca = 25, for eps_bar in {0, 36.81,
// 220.91, 1060.37} at lambda = 1 and eps_bar = 220.91 at lambda = 10, 100 strain units from a
// random placement at the default numerics (R0 = 8, stiffnesses, sigma, r_c), through
// run::simulate exactly as rbc-simulate runs it (its guards stop a run on NaN, a node moving
// more than 0.5 per step or crossing a wall, area or perimeter past tolerance). On top, no two
// membranes may have crossed at any of the 50 snapshots.
//
// The box is the seed's channel cross-section (W/R0 = 7.5) but short, L = 1.2 W (10 cells,
// phi = 0.465) instead of L = 4 W (33 cells): the same local physics at 30 % of the cost,
// so that the five runs fit the test budget (~1 min each). Re = 1 (channel Reynolds number;
// cell Reynolds number ~0.02), as in the dense runs of docs/validation.md, whose 100-strain
// counterparts at L = 4 W are recorded there.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/run_files.hpp"
#include "membranes_cross.hpp"
#include "run/average.hpp"
#include "run/simulate.hpp"
#include "suspension/placement.hpp"

namespace rbc::validation {
namespace {

struct Case {
  double eps_bar;
  double lambda;
};

void PrintTo(const Case& c, std::ostream* os) { *os << "eps_bar " << c.eps_bar << ", lambda " << c.lambda; }

class DenseSuspension : public ::testing::TestWithParam<Case> {};

TEST_P(DenseSuspension, RunsOneHundredStrainUnitsWithoutBreachOrCrossing) {
  const Case c = GetParam();
  io::CaseHeader header;
  header.scene_text = fmt::format(
      "[channel]\nlength = 1.2\n[cells]\nhematocrit = 0.46\nviscosity_contrast = {}\n"
      "[adhesion]\nenergy = {}\n[flow]\ncapillary = 25.0\nreynolds = 1.0\n[numerics]\n"
      "radius_lattice = 8.0\n[run]\nstrain = 100.0\noutput_every = 0.5\nsnapshot_every = 2.0\n",
      c.lambda, c.eps_bar);
  header.scene = units::parse_scene(header.scene_text, "dense test");
  header.parameters = units::derive(header.scene);
  const units::LatticeParameters& p = header.parameters;
  ASSERT_EQ(p.cells, 10);
  const std::vector<membrane::Vec2> nodes = suspension::initial_cells(header.scene, p);

  std::ostringstream log;
  run::SimulateOptions options;
  options.progress_every = 0;
  io::RawSeries series;
  ASSERT_NO_THROW(series = run::simulate(header, nodes, options, {}, nullptr, log)) << log.str();

  ASSERT_NEAR(series.strain.back(), 100.0, 1e-9);
  const std::size_t n = static_cast<std::size_t>(p.nodes_per_cell), cells = series.cells();
  const std::size_t per_snapshot = 2 * n * cells;
  ASSERT_EQ(series.snapshot_strain.size(), 51u);
  for (std::size_t s = 0; s < series.snapshot_strain.size(); ++s) {
    std::vector<membrane::Vec2> at(n * cells);
    for (std::size_t k = 0; k < at.size(); ++k)
      at[k] = {series.snapshot_nodes[s * per_snapshot + 2 * k],
               series.snapshot_nodes[s * per_snapshot + 2 * k + 1]};
    for (std::size_t a = 0; a < cells; ++a)
      for (std::size_t b = a + 1; b < cells; ++b)
        ASSERT_FALSE(membranes_cross(std::span(at).subspan(a * n, n), std::span(at).subspan(b * n, n),
                                     p.nx))
            << "cells " << a << " and " << b << " crossed by strain " << series.snapshot_strain[s];
  }
  const double area = *std::max_element(series.area_drift.begin(), series.area_drift.end());
  const double perimeter =
      *std::max_element(series.perimeter_drift.begin(), series.perimeter_drift.end());
  RecordProperty("largest_area_drift", fmt::format("{:.3g}", area));
  RecordProperty("largest_perimeter_drift", fmt::format("{:.3g}", perimeter));
  RecordProperty("mean_cluster_size_at_end", fmt::format("{:.3g}", series.mean_cluster_size.back()));
  // The cell flux by counting crossings of x = 0 agrees with the centroid form within errors.
  const results::Average avg = run::average(series, {});
  const double centroid = avg.flux_ratio->mean;
  const double counted = avg.flux_ratio_crossings->mean;
  const double error = std::hypot(avg.flux_ratio->stderr_, avg.flux_ratio_crossings->stderr_);
  EXPECT_GT(series.crossings.back(), 100.0);
  EXPECT_NEAR(counted, centroid, 2 * error);
  fmt::print("eps_bar {} lambda {}: area drift {:.3g}, perimeter drift {:.3g}, Qc/Q0 {:.4f} +- {:.4f} "
             "(centroids), {:.4f} +- {:.4f} (crossings: {})\n",
             c.eps_bar, c.lambda, area, perimeter, centroid, avg.flux_ratio->stderr_,
             counted, avg.flux_ratio_crossings->stderr_, series.crossings.back());
}

INSTANTIATE_TEST_SUITE_P(
    PhiPoint46Ca25, DenseSuspension,
    ::testing::Values(Case{0.0, 1.0}, Case{36.81, 1.0}, Case{220.91, 1.0}, Case{1060.37, 1.0},
                      Case{220.91, 10.0}),
    [](const auto& test) {
      return fmt::format("eps{}_lambda{}", static_cast<int>(test.param.eps_bar),
                         static_cast<int>(test.param.lambda));
    });

}  // namespace
}  // namespace rbc::validation
