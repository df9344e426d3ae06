// The claims checker on synthetic evidence with known verdicts: each verdict follows its
// stated criterion, and too little data gives "not resolved", never a verdict either way.
#include <gtest/gtest.h>

#include "claims/claims.hpp"

namespace rbc::claims {
namespace {

using nlohmann::json;

json estimate(double m, double e) { return {{"mean", m}, {"stderr", e}}; }

json group(double ca, double eps, const char* shape, double phi_star, double max) {
  json g{{"case", {{"capillary", ca}, {"adhesion_energy", eps}}}, {"shape", shape}};
  g["phi_star"] = std::string(shape) == "interior" ? estimate(phi_star, 0.01) : json(nullptr);
  g["flux_ratio_extreme"] = std::string(shape) == "interior" ? estimate(max, 0.005) : json(nullptr);
  return g;
}

json dense(double eps, double breakups, double strain) {
  return {{"case", {{"adhesion_energy", eps}, {"capillary", 25.0}}},
          {"strain", strain},
          {"steady_from", 10.0},
          {"aggregation", {{"breakups_per_strain", breakups}}},
          {"concentration_profile", {{"y", {0.25, 0.5, 0.75}}, {"phi", {0.3, 0.3, 0.3}}}}};
}

json sweep_point(double lambda, double eps, double ca, double eta, int seed = 1) {
  return {{"case", {{"viscosity_contrast", lambda}, {"adhesion_energy", eps}, {"capillary", ca}, {"seed", seed}}},
          {"relative_viscosity", estimate(eta, 0.01)}};
}

// eta_eff at Ca 0.9 and 90 for eps_bar 0 and 220.91 at lambda 1 and 10.
std::vector<json> capillary_sweep(double low1, double high1, double low10, double high10, int seed = 1) {
  return {sweep_point(1, 0, 0.9, 1.9, seed),    sweep_point(1, 0, 90, 1.80, seed),
          sweep_point(1, 220.91, 0.9, low1, seed), sweep_point(1, 220.91, 90, high1, seed),
          sweep_point(10, 0, 0.9, 2.4, seed),   sweep_point(10, 0, 90, 2.30, seed),
          sweep_point(10, 220.91, 0.9, low10, seed), sweep_point(10, 220.91, 90, high10, seed)};
}

const Verdict& find(const std::vector<Verdict>& v, int claim) { return v.at(static_cast<std::size_t>(claim - 1)); }

TEST(Claims, VerdictsFollowTheirCriteria) {
  Evidence e;
  e.flux_fit = {{"groups", {group(0.9, 0, "interior", 0.30, 0.30), group(0.9, 220.91, "interior", 0.40, 0.33),
                            group(25, 0, "interior", 0.32, 0.30), group(25, 220.91, "interior", 0.35, 0.39)}}};
  const auto v = check_claims(e);
  EXPECT_EQ(find(v, 1).verdict, "reproduced");   // all interior
  EXPECT_EQ(find(v, 2).verdict, "reproduced");   // phi* 0.30 -> 0.40, errors 0.01
  EXPECT_EQ(find(v, 4).verdict, "reproduced");   // 0.30 -> 0.39: +30 %
  EXPECT_EQ(find(v, 7).verdict, "not resolved");  // no data for it
  e.flux_fit["groups"][3] = group(25, 220.91, "interior", 0.35, 0.29);
  e.flux_fit["groups"][1] = group(0.9, 220.91, "rising", 0, 0);
  const auto w = check_claims(e);
  EXPECT_EQ(find(w, 1).verdict, "not reproduced");  // a quarter monotonic
  EXPECT_EQ(find(w, 2).verdict, "not resolved");    // no phi* at the largest eps_bar
  EXPECT_EQ(find(w, 4).verdict, "not reproduced");  // adhesion lowers the maximum
}

json dense_seed(double eps, double breakups, double strain, int seed) {
  json a = dense(eps, breakups, strain);
  a["case"]["seed"] = seed;
  return a;
}

TEST(Claims, BreakUpRatesNeedLongRuns) {
  Evidence e;
  // 12 break-ups in 40 steady strain units: 0.3 +- 0.087, significantly above 0.05 and above
  // the strong case's none (0 +- 0.025).
  e.dense_runs = {dense(0, 1.5, 50), dense(36.81, 0.3, 50), dense(1060.37, 0.0, 50)};
  EXPECT_EQ(find(check_claims(e), 10).verdict, "reproduced");
  EXPECT_NE(find(check_claims(e), 10).measured.find("0.3 ± 0.087 (12 break-ups in 40 strain units, 1 runs)"), std::string::npos)
      << find(check_claims(e), 10).measured;
  e.dense_runs = {dense(0, 1.5, 12), dense(36.81, 0.0, 12), dense(1060.37, 0.0, 12)};
  EXPECT_EQ(find(check_claims(e), 10).verdict, "not resolved");  // 2 steady strain units only
  // None in 100 strain units: 0 +- 0.01, significantly below 0.05.
  e.dense_runs = {dense(0, 1.5, 110), dense(36.81, 0.0, 110), dense(1060.37, 0.0, 110)};
  EXPECT_EQ(find(check_claims(e), 10).verdict, "not reproduced");
  // None in 40 does not exclude 0.05 (two expected, none seen one time in seven).
  e.dense_runs = {dense(0, 1.5, 50), dense(36.81, 0.0, 50), dense(1060.37, 0.0, 50)};
  EXPECT_EQ(find(check_claims(e), 10).verdict, "not resolved");
  // The strong case breaking up more than a tenth as often is no irreversibility.
  e.dense_runs = {dense(36.81, 0.3, 50), dense(1060.37, 0.05, 50)};
  EXPECT_EQ(find(check_claims(e), 10).verdict, "not resolved");
  EXPECT_NE(markdown(check_claims(e), "quick").find("| 10 |"), std::string::npos);
  EXPECT_EQ(markdown(check_claims(e), "quick").rfind("# The seed's claims at profile `quick`\n", 0), 0u);
  EXPECT_EQ(markdown(check_claims(e), "quick", "Claims on a wider ladder").rfind("# Claims on a wider ladder\n", 0), 0u);
}

// The quick study's case (docs/claims.md): seed 1 broke up 3 times in 32 steady strain units,
// seed 2 not once in 30. Their mean, 0.047, sits on the threshold with the seeds' spread as its
// error (0.047): the rate is not placed on either side. Many seeds that agree place it.
TEST(Claims, BreakUpRatesCarryTheSeedsSpreadAndTheCountingError) {
  Evidence e;
  e.dense_runs = {dense_seed(36.81, 3.0 / 32, 42, 1), dense_seed(36.81, 0.0, 40, 2),
                  dense_seed(1060.37, 0.0, 42, 1), dense_seed(1060.37, 0.0, 40, 2)};
  const Verdict quick = find(check_claims(e), 10);
  EXPECT_EQ(quick.verdict, "not resolved") << quick.measured;
  EXPECT_NE(quick.measured.find("0.0469 ± 0.047 (3 break-ups in 62 strain units, 2 runs)"), std::string::npos) << quick.measured;
  e.dense_runs.clear();
  for (int seed = 1; seed <= 4; ++seed) {
    e.dense_runs.push_back(dense_seed(36.81, 0.2, 50, seed));  // 8 in 40 each
    e.dense_runs.push_back(dense_seed(1060.37, 0.0, 50, seed));
  }
  EXPECT_EQ(find(check_claims(e), 10).verdict, "reproduced") << find(check_claims(e), 10).measured;
  // Four seeds that disagree (16, 0, 0, 0 break-ups) leave the mean 0.1 +- 0.1: not placed.
  e.dense_runs.clear();
  for (int seed = 1; seed <= 4; ++seed) {
    e.dense_runs.push_back(dense_seed(36.81, seed == 1 ? 0.4 : 0.0, 50, seed));
    e.dense_runs.push_back(dense_seed(1060.37, 0.0, 50, seed));
  }
  EXPECT_EQ(find(check_claims(e), 10).verdict, "not resolved") << find(check_claims(e), 10).measured;
}

// A lambda = 10 run of flux-hematocrit-lambda10 at Ca = 25: its rate over strain - 10 steady
// strain units.
json lambda10_run(double eps, double phi, double breakups, double strain, int seed) {
  return {{"case", {{"adhesion_energy", eps}, {"capillary", 25.0}, {"viscosity_contrast", 10.0}, {"seed", seed}}},
          {"hematocrit", phi},
          {"strain", strain},
          {"steady_from", 10.0},
          {"aggregation", {{"breakups_per_strain", breakups}}}};
}

// Claim 8 judges each adhesive lambda = 10 point's rate with its counting error against claim
// 10's reversible rate (0.05), beside the flux at lambda = 10 against lambda = 1.
TEST(Claims, LambdaTenAggregatesMustBreakUpSignificantlyLessThanReversibleOnes) {
  Evidence e;
  e.flux_fit = {{"groups", {group(25, 36.81, "interior", 0.35, 0.30), group(25, 220.91, "interior", 0.35, 0.31)}}};
  e.lambda10_fit = {{"groups", {group(25, 36.81, "interior", 0.35, 0.26), group(25, 220.91, "interior", 0.35, 0.27)}}};
  const auto runs = [](double rate, double strain, int seeds) {
    std::vector<json> r;
    for (double eps : {36.81, 220.91})
      for (double phi : {0.2, 0.46})
        for (int seed = 1; seed <= seeds; ++seed) r.push_back(lambda10_run(eps, phi, rate, strain, seed));
    return r;
  };
  // None in 40 steady strain units, two seeds: 0 +- 0.018 at each point, below 0.05.
  e.lambda10_runs = runs(0.0, 50, 2);
  const Verdict held = find(check_claims(e), 8);
  EXPECT_EQ(held.verdict, "reproduced") << held.measured;
  EXPECT_NE(held.measured.find("4 of 4 adhesive lambda = 10 points break up significantly less than 0.05 times per strain unit, 0 significantly more"),
            std::string::npos) << held.measured;
  // One seed: none in 40 strain units does not exclude 0.05 (0 +- 0.025).
  e.lambda10_runs = runs(0.0, 50, 1);
  EXPECT_EQ(find(check_claims(e), 8).verdict, "not resolved") << find(check_claims(e), 8).measured;
  // The seeds of one point are pooled, not the points: one point whose two seeds break up 3
  // times in 30 strain units each (0.1 +- 0.041) is placed on neither side.
  e.lambda10_runs = runs(0.0, 50, 2);
  e.lambda10_runs[2] = lambda10_run(36.81, 0.46, 0.1, 40, 1);
  e.lambda10_runs[3] = lambda10_run(36.81, 0.46, 0.1, 40, 2);
  const Verdict marginal = find(check_claims(e), 8);
  EXPECT_EQ(marginal.verdict, "not resolved") << marginal.measured;
  EXPECT_NE(marginal.measured.find("the most: 0.1 ± 0.041 (6 break-ups in 60 strain units, 2 runs) at Ca = 25, eps_bar = 36.81, phi = 0.46"),
            std::string::npos) << marginal.measured;
  // 12 break-ups in 40 strain units at that point (0.3 +- 0.061): reversible, so refuted.
  e.lambda10_runs[2] = lambda10_run(36.81, 0.46, 0.3, 50, 1);
  e.lambda10_runs[3] = lambda10_run(36.81, 0.46, 0.3, 50, 2);
  EXPECT_EQ(find(check_claims(e), 8).verdict, "not reproduced");
  // Runs too short to count: not resolved whatever they show.
  e.lambda10_runs = runs(0.0, 25, 2);
  EXPECT_EQ(find(check_claims(e), 8).verdict, "not resolved");
  // Robust aggregates but a flux that does not drop at lambda = 10.
  e.lambda10_runs = runs(0.0, 50, 2);
  e.lambda10_fit["groups"][1] = group(25, 220.91, "interior", 0.35, 0.33);
  EXPECT_EQ(find(check_claims(e), 8).verdict, "not reproduced");
  e.lambda10_fit["groups"][1] = group(25, 220.91, "interior", 0.35, 0.31);  // equal: one of two lower
  EXPECT_EQ(find(check_claims(e), 8).verdict, "not resolved");
}

TEST(Claims, ShearThinningAndMergingAtHighCa) {
  Evidence e;
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.45);
  EXPECT_EQ(find(check_claims(e), 7).verdict, "reproduced");  // lambda 1 merges, lambda 10 not
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.31);
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not resolved");  // lambda 10 merges too
  e.capillary_runs = capillary_sweep(2.3, 2.0, 2.6, 2.45);
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not reproduced");  // lambda 1 stays apart
  e.capillary_runs = capillary_sweep(1.7, 1.81, 2.6, 2.45);
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not reproduced");  // thickens
  // lambda = 1 only (make shear-thinning): a rising curve still refutes the claim, thinning
  // curves that merge leave it open (its lambda = 10 part is not judged).
  e.capillary_runs.resize(4);
  const Verdict thickens = find(check_claims(e), 7);
  EXPECT_EQ(thickens.verdict, "not reproduced");
  EXPECT_NE(thickens.measured.find("1 of 2 (lambda, eps_bar) curves fall significantly from the smallest to the largest Ca, 1 rise"), std::string::npos);
  EXPECT_NE(thickens.measured.find("eps_bar 220.91: 1.7 ± 0.01 at Ca = 0.9 to 1.81 ± 0.01 at Ca = 90"), std::string::npos);
  EXPECT_NE(thickens.measured.find("lambda = 10 not run"), std::string::npos);
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.45);
  e.capillary_runs.resize(4);
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not resolved");
  e.capillary_runs.resize(2);  // the one curve without adhesion
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not resolved");
  e.capillary_runs = {sweep_point(1, 0, 0.9, 1.8), sweep_point(1, 0, 90, 1.9)};
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not reproduced");
  e.capillary_runs = {sweep_point(10, 0, 0.9, 2.4), sweep_point(10, 0, 90, 2.3)};
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not resolved");  // no lambda = 1 sweep
  // Two seeds that each fall while their pooled ends (2.0 ± 0.1, 1.875 ± 0.075) do not differ
  // significantly: the fall paired by seed is reported, and the verdict stays the pooled one.
  e.capillary_runs = {sweep_point(1, 0, 0.9, 1.9, 1), sweep_point(1, 0, 90, 1.8, 1),
                      sweep_point(1, 0, 0.9, 2.1, 2), sweep_point(1, 0, 90, 1.95, 2)};
  const Verdict paired = find(check_claims(e), 7);
  EXPECT_EQ(paired.verdict, "not resolved");
  EXPECT_NE(paired.measured.find("eps_bar 0: 2 ± 0.1 at Ca = 0.9 to 1.88 ± 0.075 at Ca = 90 (paired by seed: 2 of 2 fall, by 0.125 ± 0.025 on average)"),
            std::string::npos) << paired.measured;
  e.capillary_runs[3] = sweep_point(1, 0, 90, 2.15, 2);  // seed 2 rises: one of two falls
  EXPECT_NE(find(check_claims(e), 7).measured.find("(paired by seed: 1 of 2 fall, by 0.025 ± 0.075 on average)"), std::string::npos)
      << find(check_claims(e), 7).measured;
  e.capillary_runs.resize(3);  // seed 2 without its Ca = 90: one pair, nothing paired to report
  EXPECT_EQ(find(check_claims(e), 7).measured.find("paired"), std::string::npos);
  // The merging half paired by seed too: at Ca = 90, lambda = 10's eps_bar 220.91 lies 0.05 and
  // 0.15 above eps_bar 0 for seeds 1 and 2 (0.1 ± 0.05); the curve without adhesion gets none.
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.35, 1);
  for (const json& r : capillary_sweep(2.3, 1.81, 2.6, 2.45, 2)) e.capillary_runs.push_back(r);
  const Verdict merging = find(check_claims(e), 7);
  EXPECT_NE(merging.measured.find("eps_bar 220.91: 2.6 ± 0.0071 at Ca = 0.9 to 2.4 ± 0.05 at Ca = 90 (paired by seed: 2 of 2 fall, by 0.2 ± 0.05 on average)"
                                  " (at Ca = 90, minus eps_bar 0 paired by seed: 0.1 ± 0.05 over 2 seeds)"),
            std::string::npos) << merging.measured;
  const std::size_t without = merging.measured.find("lambda = 10, eta_eff/eta0: eps_bar 0:");
  ASSERT_NE(without, std::string::npos);
  const std::string without_adhesion = merging.measured.substr(without, merging.measured.find("eps_bar 220.91", without) - without);
  EXPECT_EQ(without_adhesion.find("minus"), std::string::npos) << without_adhesion;
}

// A group of rbc-fit adhesion (value "max_flux_ratio") or viscosity ("normalized_viscosity", at
// phi = 0.46): its fitted shape and optimum, and its data as (eps_bar, value), errors 0.005
// (flux) or 0.05 ([eta]).
json optimum(double ca, const char* shape, double star, double star_err, const char* value,
             std::vector<std::pair<double, double>> data) {
  json g{{"case", {{"capillary", ca}, {"hematocrit", 0.46}}}, {"shape", shape}, {"data", json::array()}};
  g["adhesion_energy_star"] = std::string(shape) == "interior" ? estimate(star, star_err) : json(nullptr);
  const double err = std::string(value) == "max_flux_ratio" ? 0.005 : 0.05;
  for (const auto& [eps, y] : data) g["data"].push_back({{"adhesion_energy", eps}, {value, y}, {"stderr", err}});
  return g;
}

// Claim 3 needs an optimum at every Ca that the data show, not only the quadratic's vertex,
// and eps_bar* growing with Ca.
TEST(Claims, OptimalAdhesionMustBeShownByTheDataAndGrowWithCa) {
  const auto peaked = [](double ca, double star, double err) {
    return optimum(ca, "interior", star, err, "max_flux_ratio", {{0.5 * star, 0.28}, {star, 0.30}, {4 * star, 0.27}});
  };
  Evidence e;
  e.adhesion_fit = {{"groups", {peaked(9, 60, 10), peaked(25, 140, 20), peaked(90, 500, 100)}}};
  EXPECT_EQ(find(check_claims(e), 3).verdict, "reproduced");
  // Ca = 90's flux only rises (by less than its errors): its vertex is the fit's, not the data's.
  e.adhesion_fit["groups"][2] = optimum(90, "interior", 500, 100, "max_flux_ratio", {{132, 0.27}, {530, 0.275}, {4241, 0.28}});
  EXPECT_EQ(find(check_claims(e), 3).verdict, "not resolved");
  EXPECT_NE(find(check_claims(e), 3).measured.find("not shown by the data"), std::string::npos);
  // An optimum that moves to lower eps_bar as Ca grows.
  e.adhesion_fit["groups"][2] = peaked(90, 30, 5);
  EXPECT_EQ(find(check_claims(e), 3).verdict, "not reproduced");
  // No fit has an interior maximum.
  e.adhesion_fit = {{"groups", {optimum(9, "falling", 0, 0, "max_flux_ratio", {{27.5, 0.3}, {158, 0.2}}),
                                optimum(25, "rising", 0, 0, "max_flux_ratio", {{36.81, 0.2}, {220.91, 0.3}})}}};
  EXPECT_EQ(find(check_claims(e), 3).verdict, "not reproduced");
}

// Claim 6 likewise: a minimum of [eta] at phi = 0.46 that the data show, at two Ca that differ.
TEST(Claims, ViscosityMinimumMustBeShownByTheData) {
  Evidence e;
  e.viscosity_fit = {{"groups", {optimum(9, "interior", 50, 10, "normalized_viscosity", {{27.5, 2.3}, {53, 2.1}, {158, 2.7}}),
                                 optimum(25, "interior", 140, 20, "normalized_viscosity", {{36.81, 2.5}, {147, 2.0}, {883, 3.1}})}}};
  EXPECT_EQ(find(check_claims(e), 6).verdict, "reproduced");
  // Rising [eta] whose quadratic puts its vertex next to the first point.
  e.viscosity_fit["groups"][0] = optimum(9, "interior", 8, 3, "normalized_viscosity", {{5.2, 2.1}, {15.1, 2.3}, {158, 2.7}});
  EXPECT_EQ(find(check_claims(e), 6).verdict, "not resolved");
}

// Replicas are pooled before judging: two seeds that agree change nothing; two whose lambda = 10
// values at Ca = 90 lie 0.3 apart leave their mean (2.30) within its error of the other curve's.
TEST(Claims, ReplicasArePooledBeforeJudging) {
  Evidence e;
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.45);
  const auto again = capillary_sweep(2.3, 1.81, 2.6, 2.45, 2);
  e.capillary_runs.insert(e.capillary_runs.end(), again.begin(), again.end());
  EXPECT_EQ(find(check_claims(e), 7).verdict, "reproduced");
  e.capillary_runs = capillary_sweep(2.3, 1.81, 2.6, 2.45);
  const auto spread = capillary_sweep(2.3, 1.81, 2.6, 2.15, 2);
  e.capillary_runs.insert(e.capillary_runs.end(), spread.begin(), spread.end());
  EXPECT_EQ(find(check_claims(e), 7).verdict, "not resolved");
}

}  // namespace
}  // namespace rbc::claims
