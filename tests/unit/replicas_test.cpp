// Pooling replicas (analysis/replicas.hpp, results/pool.hpp): runs that differ only in the
// placement seed become one point whose error is the standard error of their mean from their
// own spread, never below the block errors; everything else of the record pooled by its rule.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/replicas.hpp"
#include "average_fixture.hpp"
#include "fit/optima.hpp"
#include "results/pool.hpp"

namespace rbc::analysis {
namespace {

using nlohmann::json;
using results::Average;
using results::pool_replicas;

Average run(std::int64_t seed, double phi, int cells, double q, double q_err) {
  return testing::average(
      {{"case", {{"capillary", 25.0}, {"adhesion_energy", 36.81}, {"seed", seed}}},
       {"hematocrit", phi},
       {"cells", cells},
       {"flux_ratio", {{"mean", q}, {"stderr", q_err}}},
       {"cell_velocity", nullptr},
       {"steady_from", 10.0 + static_cast<double>(seed)},
       {"concentration_profile", {{"y", {0.25, 0.75}}, {"phi", {0.1 * q, 0.2}}, {"stderr", {q_err, 0.0}}}},
       {"cost", {{"cpu_seconds", 60.0}, {"threads", 1.0}}},
       {"quality", {{"area_drift", 1e-4 * static_cast<double>(seed)}, {"flux_error_blocks", 20 - seed},
                    {"flux_error_trusted", seed != 3}}}});
}

// The pooled estimate's parts, by hand: means 1, 2, 3 (S = 1) with block errors 0.1 give the
// error S / sqrt(3); two means closer than their block errors keep the block errors' floor.
TEST(Replicas, PoolEstimateGivesMeanSpreadAndErrorWithItsFloor) {
  const Pooled p = pool_estimate({1.0, 2.0, 3.0}, {0.1, 0.1, 0.1});
  EXPECT_DOUBLE_EQ(p.mean, 2.0);
  EXPECT_DOUBLE_EQ(p.spread, 1.0);
  EXPECT_DOUBLE_EQ(p.error, 1.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(p.typical, 0.1);
  const Pooled close = pool_estimate({1.0, 1.001}, {0.3, 0.4});
  EXPECT_NEAR(close.spread, 0.001 / std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(close.error, std::sqrt((0.09 + 0.16) / 2.0 / 2.0));
  EXPECT_DOUBLE_EQ(close.typical, 0.35);
  EXPECT_THROW(pool_estimate({1.0}, {0.1}), std::invalid_argument);
  EXPECT_THROW(pool_estimate({1.0, 2.0}, {0.1}), std::invalid_argument);
}

TEST(Replicas, PooledErrorIsTheSpreadOfTheMeanNeverBelowTheBlockErrors) {
  // Three seeds at phi = 0.3 spread by 0.01 (block errors 0.001), one run at phi = 0.4.
  const std::vector<Average> runs{run(1, 0.3, 14, 0.20, 0.001), run(2, 0.3, 14, 0.21, 0.001),
                                  run(3, 0.3, 14, 0.19, 0.001), run(1, 0.4, 18, 0.25, 0.002)};
  const std::vector<Average> points = pool_replicas(runs);
  ASSERT_EQ(points.size(), 2u);
  const Average& p = points[0];
  EXPECT_EQ(p.seeds, (std::vector<long>{1, 2, 3}));
  EXPECT_FALSE(results::to_json(p)["case"].contains("seed"));
  EXPECT_EQ(p.case_.capillary, 25.0);
  EXPECT_EQ(p.hematocrit, 0.3);
  EXPECT_EQ(p.cells, 14);
  EXPECT_NEAR(p.flux_ratio->mean, 0.20, 1e-15);
  EXPECT_NEAR(*p.flux_ratio->replica_sd, 0.01, 1e-15);
  EXPECT_NEAR(p.flux_ratio->stderr_, 0.01 / std::sqrt(3.0), 1e-15);
  EXPECT_FALSE(p.cell_velocity.has_value());
  EXPECT_DOUBLE_EQ(p.steady_from, 12.0);
  // The profile point by point: the varying entry like the scalar, the constant one stays.
  EXPECT_NEAR(p.concentration_profile.value[0], 0.02, 1e-15);
  EXPECT_NEAR(p.concentration_profile.stderr_[0], 0.001 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(p.concentration_profile.value[1], 0.2);
  EXPECT_EQ(p.concentration_profile.y, (std::vector<double>{0.25, 0.75}));
  EXPECT_DOUBLE_EQ(p.cost->cpu_seconds, 180.0);  // all three runs
  EXPECT_DOUBLE_EQ(p.cost->threads, 1.0);
  EXPECT_DOUBLE_EQ(p.quality.area_drift, 3e-4);  // the worst
  EXPECT_EQ(p.quality.flux_error_blocks, 17);
  EXPECT_EQ(p.quality.flux_error_trusted, false);

  // A point with one run keeps its values and block error.
  const Average& single = points[1];
  EXPECT_EQ(single.seeds, (std::vector<long>{1}));
  EXPECT_FALSE(results::to_json(single)["case"].contains("seed"));
  EXPECT_EQ(results::to_json(*single.flux_ratio), results::to_json(*runs[3].flux_ratio));

  // Replicas closer together than their block errors: the block errors bound the pooled one.
  const std::vector<Average> tight = pool_replicas({run(1, 0.3, 14, 0.2000, 0.004), run(2, 0.3, 14, 0.2001, 0.004)});
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_NEAR(tight[0].flux_ratio->stderr_, 0.004 / std::sqrt(2.0), 1e-15);

  // An estimate missing in one replica is missing in the point.
  Average unmeasured = run(2, 0.3, 14, 0.21, 0.001);
  unmeasured.normalized_viscosity.reset();
  const std::vector<Average> partly = pool_replicas({run(1, 0.3, 14, 0.19, 0.001), unmeasured});
  EXPECT_FALSE(partly[0].normalized_viscosity.has_value());
  EXPECT_NEAR(partly[0].flux_ratio->mean, 0.20, 1e-15);

  // Profiles of one point on different lattices cannot be pooled: refused.
  Average other = run(2, 0.3, 14, 0.21, 0.001);
  other.concentration_profile = {{0.2, 0.5, 0.8}, {0.1, 0.2, 0.3}, {0.0, 0.0, 0.0}};
  EXPECT_THROW(pool_replicas({run(1, 0.3, 14, 0.19, 0.001), other}), std::invalid_argument);

  // The same run twice is refused, not taken for two replicas that agree.
  EXPECT_THROW(pool_replicas({run(1, 0.3, 14, 0.2, 0.001), run(1, 0.3, 14, 0.2, 0.001)}), std::invalid_argument);
}

// The claim behind the rule: for replicas drawn with a realisation spread far above their block
// errors, the pooled error covers the true mean about as often as a standard error should;
// the block errors alone would cover it far less often.
TEST(Replicas, PooledErrorCoversTheTrueMean) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> realisation(0.0, 0.01);
  const int draws = 2000, seeds = 4;
  int pooled_1s = 0, block_1s = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<Average> runs;
    for (int s = 1; s <= seeds; ++s) runs.push_back(run(s, 0.3, 14, 0.2 + realisation(rng), 0.001));
    const results::Estimate q = *pool_replicas(runs)[0].flux_ratio;
    const double miss = std::abs(q.mean - 0.2);
    pooled_1s += miss < q.stderr_;
    block_1s += miss < 0.001 / std::sqrt(double(seeds));
  }
  // Student's t with 3 degrees of freedom: P(|t| < 1) = 0.61.
  EXPECT_NEAR(pooled_1s / double(draws), 0.61, 0.04);
  EXPECT_LT(block_1s / double(draws), 0.2);
}

// The fits take replicas as one point each: one curve, one point per hematocrit.
TEST(Replicas, FitsPoolThemIntoOnePointPerHematocrit) {
  std::vector<Average> runs;
  const double phis[] = {0.1, 0.2, 0.3, 0.4, 0.46};
  for (const double phi : phis)
    for (std::int64_t s = 1; s <= 3; ++s)
      runs.push_back(run(s, phi, static_cast<int>(phi * 45), phi * (0.8 - 1.2 * phi) + 0.002 * double(s - 2), 0.001));
  const results::OptimumFit fit = fit::optimal_hematocrit(runs);
  ASSERT_EQ(fit.groups.size(), 1u);
  EXPECT_EQ(fit.groups[0].data.size(), 5u);
  // Each fitted point names its seeds and their spread (here 0.002 between neighbouring seeds).
  const results::FitPoint& point = fit.groups[0].data[0];
  EXPECT_EQ(point.seeds, (std::vector<long>{1, 2, 3}));
  EXPECT_NEAR(*point.replica_sd, 0.002, 1e-12);
  EXPECT_EQ(point.dof, 2.0);  // three seeds' spread
  EXPECT_NEAR(fit.groups[0].star->mean, 1.0 / 3.0, 1e-6);
}

// The dof a record's errors rest on: its seeds' spread (N - 1), or a single run's block error,
// taken as known.
TEST(Replicas, APooledPointsErrorRestsOnItsSeedsLessOneAndARunsOnItsBlocks) {
  const std::vector<Average> pooled = pool_replicas({run(1, 0.2, 9, 0.1, 0.01), run(2, 0.2, 9, 0.12, 0.01),
                                                     run(3, 0.2, 9, 0.11, 0.01), run(1, 0.3, 13, 0.2, 0.01)});
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(results::error_dof(pooled[0]), 2.0);
  EXPECT_TRUE(std::isinf(results::error_dof(pooled[1])));
  EXPECT_TRUE(std::isinf(results::error_dof(run(4, 0.2, 9, 0.1, 0.01))));
}

}  // namespace
}  // namespace rbc::analysis
