// Block averaging and steady-state detection on synthetic series with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/block_average.hpp"
#include "analysis/steady_state.hpp"

namespace rbc::analysis {
namespace {

std::vector<double> ar1(double phi, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(n);
  double v = noise(rng) / std::sqrt(1.0 - phi * phi);  // start in the stationary state
  for (auto& xi : x) {
    v = phi * v + noise(rng);
    xi = v;
  }
  return x;
}

TEST(BlockAverage, StandardErrorOfAnAr1Series) {
  // Exact for AR(1): var(mean) -> sigma_x^2 (1 + phi) / ((1 - phi) n), sigma_x^2 = 1/(1-phi^2).
  const double phi = 0.9;
  const std::size_t n = 1 << 16;
  const double exact = std::sqrt(1.0 / (1.0 - phi * phi) * (1.0 + phi) / (1.0 - phi) / n);
  std::vector<double> ratios;
  for (unsigned seed = 1; seed <= 20; ++seed)
    ratios.push_back(block_average(ar1(phi, n, seed)).stderr_ / exact);
  std::sort(ratios.begin(), ratios.end());
  EXPECT_NEAR(ratios[10], 1.0, 0.2);  // median within 20 %
  int within = 0;
  for (const double r : ratios) within += std::abs(r - 1.0) < 0.3;
  EXPECT_GE(within, 16);
}

TEST(BlockAverage, UncorrelatedSeriesGivesTheNaiveError) {
  const std::size_t n = 1 << 14;
  const Estimate e = block_average(ar1(0.0, n, 7));
  EXPECT_NEAR(e.stderr_ * std::sqrt(static_cast<double>(n)), 1.0, 0.2);
  EXPECT_NEAR(e.mean, 0.0, 4.0 / std::sqrt(static_cast<double>(n)));
}

TEST(SteadyState, MserCutsAnExponentialTransient) {
  std::vector<double> x = ar1(0.5, 4000, 3);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.1 * x[i] + 5.0 * std::exp(-double(i) / 100.0);
  const std::size_t cut = mser_truncation(x);
  // The transient falls below the noise (0.1 * 1.15) after ~ 100 ln(5 / 0.115) = 377 samples.
  EXPECT_GT(cut, 250u);
  EXPECT_LT(cut, 900u);
}

TEST(SteadyState, StationarySeriesIsBarelyCut) {
  EXPECT_LT(mser_truncation(ar1(0.5, 4000, 5)), 400u);
}

}  // namespace
}  // namespace rbc::analysis
