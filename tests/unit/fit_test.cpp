// The fits of rbc-fit on synthetic data from known curves: coefficients recovered exactly
// without noise; with noise the optimum lies within its stated error about as often as a
// standard error should (coverage over many draws, not one lucky draw); monotonic curves are
// reported as such; the seed's Table 1 against a single linear mapping.
#include <fmt/format.h>
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "average_fixture.hpp"
#include "fit/optima.hpp"
#include "fit/polynomial_fit.hpp"
#include "fit/table_one.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/table_one_file.hpp"

namespace rbc::fit {
namespace {

using nlohmann::json;

TEST(PolynomialFit, RecoversExactCoefficients) {
  const std::vector<double> x{0.1, 0.2, 0.3, 0.45, 0.5}, s(5, 1e-3);
  std::vector<double> y;
  for (const double v : x) y.push_back(v * (0.8 - 1.2 * v + 0.3 * v * v));
  const PolynomialFit f = fit_polynomial(x, y, s, {1, 2, 3});
  EXPECT_NEAR(f.coefficients[0], 0.8, 1e-10);
  EXPECT_NEAR(f.coefficients[1], -1.2, 1e-10);
  EXPECT_NEAR(f.coefficients[2], 0.3, 1e-10);
  EXPECT_NEAR(f.chi2, 0.0, 1e-12);
  EXPECT_THROW(fit_polynomial(std::vector<double>{1, 2}, std::vector<double>{1, 2},
                              std::vector<double>{1, 1}, {0, 1}),
               std::invalid_argument);  // as many parameters as points
}

results::Average average(double capillary, double eps, double phi, double q, double err, double eta = 0, double eta_err = 0) {
  return testing::average({{"case", {{"capillary", capillary}, {"adhesion_energy", eps}, {"viscosity_contrast", 1.0}}},
                           {"hematocrit", phi},
                           {"flux_ratio", {{"mean", q}, {"stderr", err}}},
                           {"normalized_viscosity", {{"mean", eta}, {"stderr", eta_err}}}});
}

// Qc/Q0 = phi (0.8 - 1.2 phi): phi* = 1/3, max 2/15, sampled at six hematocrits with noise.
TEST(OptimalHematocrit, OptimumWithinItsErrorAsOftenAsAStandardErrorShould) {
  const double phis[] = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5}, sigma = 0.004;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, sigma);
  const int draws = 300;
  int phi_1s = 0, phi_2s = 0, max_1s = 0, max_2s = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<results::Average> runs;
    for (const double phi : phis) runs.push_back(average(25, 0, phi, phi * (0.8 - 1.2 * phi) + noise(rng), sigma));
    const results::FitGroup g = optimal_hematocrit(runs).groups[0];
    ASSERT_EQ(g.shape, "interior");
    const double dphi = std::abs(g.star->mean - 1.0 / 3.0) / g.star->stderr_;
    const double dmax = std::abs(g.extreme->mean - 2.0 / 15.0) / g.extreme->stderr_;
    phi_1s += dphi < 1;
    phi_2s += dphi < 2;
    max_1s += dmax < 1;
    max_2s += dmax < 2;
  }
  RecordProperty("phi_star_within_1_2_stderr", std::to_string(phi_1s) + " " + std::to_string(phi_2s));
  RecordProperty("max_within_1_2_stderr", std::to_string(max_1s) + " " + std::to_string(max_2s));
  // Nominal 68 % and 95 %; the Birge scaling (never below the stated errors) errs wide.
  EXPECT_GT(phi_1s, 0.60 * draws);
  EXPECT_LT(phi_1s, 0.85 * draws);
  EXPECT_GT(phi_2s, 0.90 * draws);
  EXPECT_GT(max_1s, 0.60 * draws);
  EXPECT_LT(max_1s, 0.85 * draws);
  EXPECT_GT(max_2s, 0.90 * draws);
}

// The same curve, each hematocrit run with three placement seeds: the pooled points' errors
// come from two-dof spreads, and the fitted optimum's effective dof (Welch-Satterthwaite over the
// points' shares) makes a t interval that covers phi* = 1/3 at 95 % about as often as it should.
// The least sure point's dof (two) would make it far too wide; an infinite dof too narrow.
TEST(OptimalHematocrit, TheOptimumsEffectiveDofGivesIntervalsOfTheirNominalCoverage) {
  const double phis[] = {0.05, 0.1, 0.2, 0.3, 0.4, 0.5}, sigma = 0.004;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, sigma);
  const int draws = 400;
  int covered_t = 0, covered_normal = 0, max_covered_t = 0;
  double dof_sum = 0;
  for (int d = 0; d < draws; ++d) {
    std::vector<results::Average> runs;
    for (const double phi : phis)
      for (const long seed : {1, 2, 3}) {
        results::Average a = average(25, 0, phi, phi * (0.8 - 1.2 * phi) + noise(rng), 1e-6);
        a.case_.seed = seed;
        runs.push_back(a);
      }
    const results::FitGroup g = optimal_hematocrit(runs).groups[0];
    ASSERT_EQ(g.shape, "interior");
    ASSERT_EQ(g.data[0].dof, 2.0);
    ASSERT_GT(g.star_dof, 2.0);
    ASSERT_LT(g.star_dof, 12.0);
    dof_sum += g.star_dof;
    const double off = std::abs(g.star->mean - 1.0 / 3.0) / g.star->stderr_;
    covered_t += off < gsl_cdf_tdist_Pinv(0.975, g.star_dof);
    covered_normal += off < 1.96;
    ASSERT_EQ(g.extreme_dof, 2.0);  // the least sure point's: the count would cover 90 % here
    const double max_off = std::abs(g.extreme->mean - 2.0 / 15.0) / g.extreme->stderr_;
    max_covered_t += max_off < gsl_cdf_tdist_Pinv(0.975, g.extreme_dof);
  }
  RecordProperty("coverage_t_normal_mean_dof_max", fmt::format("{} {} {:.2f} {}", covered_t, covered_normal, dof_sum / draws, max_covered_t));
  EXPECT_GT(covered_t, 0.92 * draws);
  EXPECT_LT(covered_t, 0.99 * draws);
  EXPECT_LT(covered_normal, covered_t);
  // The maximum there, at its least sure point's dof: never below nominal (96 %).
  EXPECT_GT(max_covered_t, 0.94 * draws);
}

TEST(OptimalHematocrit, MonotonicCurvesAreReportedWithoutAnOptimum) {
  std::vector<results::Average> rising;
  for (const double phi : {0.05, 0.1, 0.2, 0.3})
    rising.push_back(average(9, 0, phi, 0.5 * phi * (1 - 0.3 * phi), 0.002));
  rising.push_back(average(9, 0, 0.0, 0.0, 0.0));  // the cell-free case is not a point
  const results::FitGroup g = optimal_hematocrit(rising).groups[0];
  EXPECT_EQ(g.shape, "rising");
  EXPECT_FALSE(g.star.has_value());
  EXPECT_EQ(g.data.size(), 4u);
  // Groups are kept apart by their case.
  std::vector<results::Average> two = rising;
  for (const double phi : {0.05, 0.1, 0.2, 0.3}) two.push_back(average(25, 0, phi, 0.6 * phi * (1 - 0.3 * phi), 0.002));
  EXPECT_EQ(optimal_hematocrit(two).groups.size(), 2u);
  EXPECT_TRUE(optimal_hematocrit(two).incomplete.empty());
}

// The fit's groups left out, as "name: why" in the fit's order (that of their keys' text).
std::vector<std::string> left_out(const results::OptimumFit& fit) {
  std::vector<std::string> out;
  for (const results::IncompleteGroup& g : fit.incomplete) out.push_back(results::group_name(g.key) + ": " + g.why);
  return out;
}

// A group whose data stop short of the fit's phi range (its last runs not finished, or stopped
// on a guard) is left out and named: its "maximum" inside a cut range is not the one asked about.
TEST(OptimalHematocrit, AGroupCutShortOfTheRangeIsLeftOutAndNamed) {
  std::vector<results::Average> runs;
  for (const double phi : {0.1, 0.2, 0.3, 0.4, 0.46}) runs.push_back(average(25, 0, phi, phi * (1 - 1.2 * phi), 0.002));
  for (const double phi : {0.1, 0.2, 0.3}) runs.push_back(average(9, 158, phi, phi * (1 - 1.2 * phi), 0.002));
  for (const double phi : {0.2, 0.3, 0.4, 0.46}) runs.push_back(average(90, 0, phi, phi * (1 - 1.2 * phi), 0.002));
  const results::OptimumFit fit = optimal_hematocrit(runs);
  ASSERT_EQ(fit.groups.size(), 1u);
  EXPECT_EQ(fit.groups[0].key.case_.capillary, 25.0);
  EXPECT_EQ(left_out(fit), (std::vector<std::string>{"Ca 90, lambda 1, eps_bar 0: phi 0.2-0.46 of 0.1-0.46",
                                                      "Ca 9, lambda 1, eps_bar 158: phi 0.1-0.3 of 0.1-0.46"}));
  // It travels with the fit file.
  const results::OptimumFit back = results::optimum_fit_from_json(results::to_json(fit), "fit.json");
  EXPECT_EQ(left_out(back), left_out(fit));
  EXPECT_EQ(results::to_json(back.incomplete[1].key), results::to_json(fit.incomplete[1].key));
}

// A run still to finish (make verdicts) at a hematocrit its group has no finished run at cuts
// the group's curve, inner values too: the group is left out and named with what it waits for.
// One at a point of two finished seeds (a seed more) leaves it standing; one at a point of a
// single finished seed leaves it out (one run's block error is no spread); a group with nothing
// finished is named too, and so the fit can tell a group not run yet from one not declared.
TEST(OptimalHematocrit, AGroupWaitingForRunsIsLeftOutAndNamed) {
  const auto at = [](double ca, double eps, double phi, long seed) {
    results::Average a = average(ca, eps, phi, phi * (1 - 1.2 * phi), 0.002);
    a.case_.seed = seed;
    return a;
  };
  std::vector<results::Average> runs, pending;
  for (const double phi : {0.1, 0.2, 0.3, 0.4, 0.46})
    for (const long seed : {1, 2}) runs.push_back(at(25, 0, phi, seed));
  for (const double phi : {0.1, 0.2, 0.4, 0.46}) runs.push_back(at(9, 0, phi, 1));
  pending.push_back(at(25, 0, 0.3, 3));  // a third seed of a finished point
  pending.push_back(at(9, 0, 0.3, 1));   // Ca 9's phi 0.3: its maximum may lie there
  pending.push_back(at(9, 0, 0.3, 2));
  pending.push_back(at(90, 0, 0.2, 1));  // nothing of Ca 90 finished
  EXPECT_TRUE(optimal_hematocrit(runs).incomplete.empty());  // without them, Ca 9 would be fitted
  EXPECT_EQ(optimal_hematocrit(runs).groups.size(), 2u);
  const results::OptimumFit fit = optimal_hematocrit(runs, pending);
  ASSERT_EQ(fit.groups.size(), 1u);
  EXPECT_EQ(fit.groups[0].key.case_.capillary, 25.0);
  EXPECT_EQ(left_out(fit), (std::vector<std::string>{"Ca 9, lambda 1, eps_bar 0: pending at phi 0.3",
                                                      "Ca 90, lambda 1, eps_bar 0: no run finished"}));
  pending.push_back(at(9, 0, 0.1, 2));  // the second seed of a point of one
  EXPECT_EQ(left_out(optimal_hematocrit(runs, pending))[0], "Ca 9, lambda 1, eps_bar 0: pending at phi 0.3; one seed so far at phi 0.1");
  pending = {at(9, 0, 0.1, 2)};
  runs.push_back(at(9, 0, 0.3, 1));
  EXPECT_EQ(left_out(optimal_hematocrit(runs, pending)), std::vector<std::string>{"Ca 9, lambda 1, eps_bar 0: one seed so far at phi 0.1"});
}

// The eps_bar fits: a viscosity point waiting for an eps_bar is left out; the adhesion fit
// leaves out a (Ca, lambda) whose hematocrit fit left out an adhesive group, not one whose
// eps_bar = 0 group is left out (eps_bar = 0 is no point of it).
TEST(EpsBarFits, AGroupWaitingForAnEpsBarIsLeftOut) {
  std::vector<results::Average> runs, pending;
  for (const double e : {5.0, 15.0, 40.0}) {
    runs.push_back(average(25, e, 0.46, 0.2, 0.01, 2.0 - 0.1 * std::log(e), 0.01));
    runs.push_back(average(9, e, 0.46, 0.2, 0.01, 2.0 - 0.1 * std::log(e), 0.01));
  }
  pending.push_back(average(9, 100, 0.46, 0, 0));
  const results::OptimumFit eta = minimal_viscosity(runs, pending);
  ASSERT_EQ(eta.groups.size(), 1u);
  EXPECT_EQ(eta.groups[0].key.case_.capillary, 25.0);
  EXPECT_EQ(left_out(eta), std::vector<std::string>{"Ca 9, lambda 1, phi 0.46: pending at eps_bar 100"});

  results::OptimumFit flux;
  const auto maximum = [&](double ca, double e) {
    results::FitGroup g;
    g.key.case_ = average(ca, e, 0.3, 0, 0).case_;
    g.key.case_.seed = 0;
    g.data_extreme = results::Estimate{0.3 + 0.01 * std::log(e + 1), 0.002, std::nullopt};
    return g;
  };
  for (const double ca : {9.0, 25.0})
    for (const double e : {5.0, 15.0, 40.0}) flux.groups.push_back(maximum(ca, e));
  flux.incomplete.push_back({maximum(25, 0).key, "pending at phi 0.3"});
  EXPECT_EQ(optimal_adhesion(flux).groups.size(), 2u);
  EXPECT_TRUE(optimal_adhesion(flux).incomplete.empty());
  flux.incomplete.push_back({maximum(9, 100).key, "no run finished"});
  const results::OptimumFit adhesion = optimal_adhesion(flux);
  ASSERT_EQ(adhesion.groups.size(), 1u);
  EXPECT_EQ(adhesion.groups[0].key.case_.capillary, 25.0);
  EXPECT_EQ(left_out(adhesion), std::vector<std::string>{"Ca 9, lambda 1: eps_bar 100 left out of the hematocrit fit (no run finished)"});
}

// max Qc/Q0 = 0.3 + 0.05 x - 0.01 x^2, x = ln eps_bar: eps_bar* = e^2.5; and [eta] with a
// minimum at the same place.
TEST(OptimalAdhesion, RecoversTheOptimumInLogEpsWithHonestErrors) {
  const double eps[] = {2, 5, 15, 40, 100}, sigma = 0.002;
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, sigma);
  const int draws = 300;
  int within = 0, within_eta = 0;
  for (int d = 0; d < draws; ++d) {
    results::OptimumFit fit;
    const auto maximum = [&](double e, double mean) {
      results::FitGroup g;
      g.key.case_ = average(25, e, 0.3, 0, 0).case_;
      g.data_extreme = results::Estimate{mean, sigma, std::nullopt};  // where its data peak in phi
      return g;
    };
    std::vector<results::Average> runs;
    for (const double e : eps) {
      const double x = std::log(e);
      fit.groups.push_back(maximum(e, 0.3 + 0.05 * x - 0.01 * x * x + noise(rng)));
      runs.push_back(average(25, e, 0.46, 0.2, 0.01, 2.0 - 0.1 * x + 0.02 * x * x + noise(rng), sigma));
    }
    fit.groups.push_back(maximum(0.0, 0.3));
    const results::FitGroup g = optimal_adhesion(fit).groups[0];
    ASSERT_EQ(g.shape, "interior");
    EXPECT_EQ(g.data.size(), 5u);  // eps_bar = 0 has no logarithm: left out
    within += std::abs(g.star->mean - std::exp(2.5)) < g.star->stderr_;
    const results::FitGroup v = minimal_viscosity(runs).groups[0];
    ASSERT_EQ(v.shape, "interior");
    within_eta += std::abs(v.star->mean - std::exp(2.5)) < v.star->stderr_;
  }
  RecordProperty("eps_star_within_1_stderr", std::to_string(within) + " " + std::to_string(within_eta));
  EXPECT_GT(within, 0.58 * draws);
  EXPECT_LT(within, 0.85 * draws);
  EXPECT_GT(within_eta, 0.58 * draws);
  EXPECT_LT(within_eta, 0.85 * draws);
}

TEST(TableOne, AProportionalTableFitsAndTheSeedsDoesNot) {
  const std::vector<TableOneRow> exact{{1, -2.0, 40.0}, {2, -3.0, 60.0}, {3, -5.0, 100.0}};
  // As the fit file holds it (results/table_one_file.hpp), which reads back unchanged.
  const auto as_file = [](const results::TableOneFit& t) {
    const json j = results::to_json(t);
    EXPECT_EQ(results::to_json(results::table_one_from_json(j, "round trip")), j);
    return j;
  };
  const json e = as_file(table_one_fit(exact, 3.0, 0.1));
  EXPECT_NEAR(e["k_per_uJ_m2"]["mean"].get<double>(), 20.0, 1e-12);
  EXPECT_EQ(e["rows_off_the_line"], 0);
  // kappa = R0^2 / k = 9 um^2 / (20 per uJ/m^2) = 4.5e-19 J.
  EXPECT_NEAR(e["implied_kappa_J"].get<double>(), 4.5e-19, 1e-30);
  const std::vector<TableOneRow> seed{{0.89, -1.88, 42.3}, {2.39, -3.748, 61.1},
                                      {4.167, -4.92, 84.33}, {8.09, -6.56, 147.7}};
  const json s = as_file(table_one_fit(seed, 3.0, 0.1));
  EXPECT_NEAR(s["k_per_uJ_m2"]["mean"].get<double>(), 19.95, 0.01);
  EXPECT_EQ(s["rows_off_the_line"], 4);  // eps_bar / |E| runs 22.5, 16.3, 17.1, 22.5
  // Read exactly: rows 1 and 4 share 22.5 (kappa = 9 / 22.5 = 4.0e-19 J), and of the printed
  // eps_bar three match an energy at that ratio: 84.33 = 22.5 x 3.748 is row 2's, printed in
  // row 3 (the middle of the column shifted); 61.1 matches none (2.716 uJ/m^2 would).
  const json& x = s["exact_reading"];
  EXPECT_NEAR(x["eps_bar_per_uJ_m2"].get<double>(), 22.5, 1e-3);
  EXPECT_EQ(x["rows_sharing_it"], 2);
  EXPECT_EQ(x["eps_bar_matching_some_energy"], 3);
  EXPECT_NEAR(x["implied_kappa_J"].get<double>(), 4.0e-19, 1e-22);
  EXPECT_EQ(x["eps_bar"][2]["energy_of_row"], 1);  // 84.33, printed in row 3 (index 2): row 2's energy
  EXPECT_TRUE(x["eps_bar"][1]["energy_of_row"].is_null());
  EXPECT_NEAR(x["eps_bar"][1]["energy_at_exact_ratio_uJ_m2"].get<double>(), 2.716, 1e-3);
  // A proportional table reads the same both ways.
  EXPECT_EQ(e["exact_reading"]["eps_bar_matching_some_energy"], 3);
}

}  // namespace
}  // namespace rbc::fit
