// Where the data put their extreme (fit/data_extreme.hpp): the vertex through the extreme inner
// point and its neighbours, its bootstrapped intervals covering a known peak at least as often as
// they say, and nothing where the data's extreme is an end of the range.
#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "fit/data_extreme.hpp"

namespace rbc::fit {
namespace {

const std::vector<double> phis{0.1, 0.2, 0.3, 0.35, 0.4, 0.43, 0.46};

// Qc/Q0 = q* (2 phi / phi* - (phi / phi*)^2): zero at phi = 0, the maximum q* at phi*.
double parabola(double phi, double phi_star, double q_star) { return q_star * (2 * phi / phi_star - phi * phi / (phi_star * phi_star)); }

std::vector<results::FitPoint> exact(double (*y)(double), double dof = 3) {
  std::vector<results::FitPoint> points;
  for (const double phi : phis) points.push_back({phi, y(phi), 1e-9, {}, std::nullopt, dof});
  return points;
}

TEST(DataExtreme, ExactDataGiveTheVertexItself) {
  const auto d = data_extreme(exact([](double phi) { return parabola(phi, 0.33, 0.3); }), +1);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->at.mean, 0.33, 1e-9);
  EXPECT_NEAR(d->value.mean, 0.3, 1e-9);
  EXPECT_LT(d->at.stderr_, 1e-6);
  // A minimum the same way (kind = -1).
  const auto m = data_extreme(exact([](double phi) { return 1 - parabola(phi, 0.33, 0.3); }), -1);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->at.mean, 0.33, 1e-9);
  EXPECT_NEAR(m->value.mean, 0.7, 1e-9);
}

// A tent peaked at a measured point: the vertex through it and its neighbours, not a cubic's.
TEST(DataExtreme, ASharpPeakIsWhereTheDataPutIt) {
  const auto d = data_extreme(exact([](double phi) { return 0.3 * (1 - std::abs(phi - 0.3) / 0.3); }), +1);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->at.mean, 0.3, 0.02);
  EXPECT_GE(d->value.mean, 0.3);
}

TEST(DataExtreme, NoneWhereAnEndIsTheExtremeOrWithTwoPoints) {
  EXPECT_FALSE(data_extreme(exact([](double phi) { return phi; }), +1));       // still rising
  EXPECT_FALSE(data_extreme(exact([](double phi) { return 1 - phi; }), +1));   // falling
  EXPECT_FALSE(data_extreme(exact([](double phi) { return 1 - phi; }), -1));   // its minimum is the last point
  auto two = exact([](double phi) { return parabola(phi, 0.33, 0.3); });
  two.resize(2);
  EXPECT_FALSE(data_extreme(two, +1));
}

// The draws summed up like a pooled point: two seeds a point (points of one dof) give an error
// of about one dof, so that t = 12.7 carries the interval's width; points of known error a normal
// one.
TEST(DataExtreme, ItsErrorsCarryTheDofOfTheirDraws) {
  std::vector<results::FitPoint> points;
  for (const double phi : phis) points.push_back({phi, parabola(phi, 0.33, 0.3), 0.005, {}, std::nullopt, 1});
  const auto few = data_extreme(points, +1);
  ASSERT_TRUE(few);
  EXPECT_LT(few->value_dof, 2.0) << few->value_dof;
  for (results::FitPoint& p : points) p.dof = INFINITY;
  const auto known = data_extreme(points, +1);
  ASSERT_TRUE(known);
  EXPECT_GT(known->value_dof, 20.0) << known->value_dof;
}

// How often the 95 % intervals cover the position and the value of a parabola peaking at 0.33
// (at 0.3) sampled at seven hematocrits by `seeds` seeds a point (noise 0.01 a seed, each
// point's error from its seeds' spread, seeds - 1 dof), over 400 draws.
std::pair<int, int> coverage(int seeds, int trials) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  int covered = 0, covered_value = 0;
  for (int draw = 0; draw < trials; ++draw) {
    std::vector<results::FitPoint> points;
    for (const double phi : phis) {
      double sum = 0, sq = 0;
      for (int k = 0; k < seeds; ++k) {
        const double y = parabola(phi, 0.33, 0.3) + noise(rng);
        sum += y;
        sq += y * y;
      }
      const double mean = sum / seeds, sd = std::sqrt((sq - seeds * mean * mean) / (seeds - 1));
      points.push_back({phi, mean, sd / std::sqrt(seeds), {}, std::nullopt, seeds - 1.0});
    }
    const auto d = data_extreme(points, +1);
    if (!d) continue;  // an end point drawn highest: not covered
    const auto t = [](double dof) { return std::isfinite(dof) ? gsl_cdf_tdist_Pinv(0.975, dof) : 1.959963984540054; };
    covered += std::abs(d->at.mean - 0.33) <= t(d->at_dof) * d->at.stderr_;
    covered_value += std::abs(d->value.mean - 0.3) <= t(d->value_dof) * d->value.stderr_;
  }
  return {covered, covered_value};
}

// At least 94 % with four seeds and with two (the paper profile's most points). (The vertex's
// propagated error alone covered 84 % with four.)
TEST(DataExtreme, ItsIntervalsCoverThePeakAtLeastAtTheirConfidence) {
  constexpr int trials = 400;
  for (const int seeds : {4, 2}) {
    const auto [covered, covered_value] = coverage(seeds, trials);
    RecordProperty(fmt::format("coverage_{}_seeds", seeds), fmt::format("{} {} of {}", covered, covered_value, trials));
    EXPECT_GE(covered, 0.94 * trials) << seeds << " seeds: " << covered << " of " << trials;
    EXPECT_GE(covered_value, 0.94 * trials) << seeds << " seeds: " << covered_value << " of " << trials;
  }
}

}  // namespace
}  // namespace rbc::fit
