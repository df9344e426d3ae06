// The claims judge on synthetic evidence: averages made here the way rbc-average writes them
// (Qc/Q0 vanishing at phi = 0, seeds that scatter), fitted by the fit stages' own code, judged.
// Every claim is driven to each of its outcomes, and to the edge of its criteria.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "claims/claims.hpp"
#include "claims/criteria.hpp"
#include "claims/curve.hpp"
#include "claims/select.hpp"
#include "claims/significance.hpp"
#include "average_fixture.hpp"
#include "fit/optima.hpp"

namespace rbc::claims {
namespace {

using nlohmann::json;

json estimate(double m, double e) { return {{"mean", m}, {"stderr", e}}; }

// The criteria the project ships (study/seed/claims.toml): the judge is tested with the numbers it
// judges by.
const Criteria& shipped() {
  static const Criteria c = read_criteria(std::string(RBC_SOURCE_DIR) + "/study/seed/claims.toml");
  return c;
}

Evidence evidence() {
  Evidence e;
  e.criteria = shipped();
  return e;
}

// One run of one seed, as rbc-average writes it (the fields the judge reads).
json run(double ca, double eps, double phi, int seed, double lambda = 1.0, double strain = 50.0) {
  return {{"case", {{"capillary", ca}, {"adhesion_energy", eps}, {"viscosity_contrast", lambda}, {"seed", seed}, {"reynolds", 1.0}}},
          {"hematocrit", phi},
          {"cells", static_cast<int>(std::lround(phi * 100))},
          {"strain", strain},
          {"steady_from", 10.0},
          {"aggregation", {{"breakups_per_strain", 0.0}}}};
}

// The seeds scatter symmetrically about the curve: +d, -d, +d, -d, ... (their mean is the curve
// for an even count).
double jitter(int seed) { return seed % 2 ? 1.0 : -1.0; }

// Qc/Q0 = q* (2 phi / phi* - (phi / phi*)^2): zero at phi = 0, the maximum q* at phi*.
double parabola(double phi, double phi_star, double q_star) { return q_star * (2 * phi / phi_star - phi * phi / (phi_star * phi_star)); }

const std::vector<double> phis = {0.1, 0.2, 0.3, 0.4, 0.46};

struct Sweep {
  std::map<double, std::vector<double>> eps_by_ca;
  std::function<std::pair<double, double>(double ca, double eps)> optimum;  // (phi*, q*)
  std::function<double(double ca, double eps, double phi)> eta = [](double, double, double) { return 3.0; };
  // Qc/Q0(phi) through (phi*, q*): the hematocrit fit's own model unless told otherwise.
  std::function<double(double phi, double phi_star, double q_star)> shape = parabola;
  int seeds = 4;
  double flux_spread = 0.004, eta_spread = 0.02, lambda = 1.0, strain = 50.0;

  std::vector<results::Average> runs() const {
    std::vector<results::Average> out;
    for (const auto& [ca, epss] : eps_by_ca)
      for (const double eps : epss)
        for (const double phi : phis)
          for (int s = 1; s <= seeds; ++s) {
            json a = run(ca, eps, phi, s, lambda, strain);
            const auto [phi_star, q_star] = optimum(ca, eps);
            a["flux_ratio"] = estimate(shape(phi, phi_star, q_star) + jitter(s) * flux_spread, 0.001);
            const double e = eta(ca, eps, phi) + jitter(s) * eta_spread;
            a["normalized_viscosity"] = estimate(e, 0.005);
            a["relative_viscosity"] = estimate(1 + phi * e, 0.002);
            out.push_back(testing::average(a));
          }
    return out;
  }
};

// The evidence of a flux-hematocrit study as make verdicts sees it: the runs `pending` picks are
// still to finish (the fits know their cases only), the others finished; the three fits.
Evidence so_far(const Sweep& s, const std::function<bool(const results::Average&)>& pending) {
  Evidence e = evidence();
  std::vector<results::Average> to_come;
  for (const results::Average& a : s.runs()) (pending(a) ? to_come : e.flux_runs).push_back(a);
  e.flux_fit = fit::optimal_hematocrit(e.flux_runs, to_come);
  // (A curve exactly flat in eps_bar, as plain() makes the maxima and the default [eta], has no
  // defined vertex, and the fit's delta method throws: such a study has no such fit.)
  try {
    e.adhesion_fit = fit::optimal_adhesion(e.flux_fit);
  } catch (const std::runtime_error&) {
  }
  try {
    e.viscosity_fit = fit::minimal_viscosity(e.flux_runs, to_come);
  } catch (const std::runtime_error&) {
  }
  return e;
}
// The runs of `from` that `pick` picks moved to `to`: runs still to finish (the judge reads
// their cases alone).
void still_to_come(std::vector<results::Average>& from, std::vector<results::Average>& to,
                   const std::function<bool(const results::Average&)>& pick) {
  for (const results::Average& a : from)
    if (pick(a)) to.push_back(a);
  std::erase_if(from, pick);
}

// Every run finished.
Evidence of_flux(const Sweep& s) {
  return so_far(s, [](const results::Average&) { return false; });
}
// Runs at (Ca, eps_bar), and at phi if given, still to finish.
std::function<bool(const results::Average&)> waiting(double ca, double eps, double phi = -1) {
  return [=](const results::Average& a) {
    return a.case_.capillary == ca && a.case_.adhesion_energy == eps && (phi < 0 || std::abs(a.hematocrit - phi) < 1e-9);
  };
}

const Verdict& claim(const std::vector<Verdict>& v, int k) { return v.at(static_cast<std::size_t>(k - 1)); }
Verdict judged(const Evidence& e, int k) { return claim(check_claims(e), k); }

analysis::ResolutionBias quick_bias() { return {{-0.20, -0.07}, {0.25, 0.55}, "the test"}; }

// A study whose every (Ca, eps_bar) has phi* = 0.3 and the maximum q* = 0.30.
Sweep plain() {
  Sweep s;
  s.eps_by_ca = {{0.9, {0.0, 5.2, 15.1, 220.91}}, {25.0, {0.0, 36.81, 73.63, 147.27, 220.91}}};
  s.optimum = [](double, double) { return std::pair{0.3, 0.30}; };
  return s;
}

// ---- Claim 1: an interior maximum shown by the data.

TEST(ClaimOne, ReproducedWhenEveryGroupsDataPeakInside) {
  const Verdict v = judged(of_flux(plain()), 1);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

TEST(ClaimOne, NotReproducedWhenAGroupStillRisesAtTheLargestPhi) {
  Sweep s = plain();
  s.optimum = [](double ca, double eps) { return std::pair{ca == 25 && eps == 220.91 ? 0.9 : 0.3, 0.30}; };
  const Verdict v = judged(of_flux(s), 1);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimOne, NotResolvedWhenTheSeedsScatterOverThePeak) {
  Sweep s = plain();
  s.flux_spread = 0.05;  // per seed: +-0.05 about a peak 0.03 above phi = 0.46's value
  const Verdict v = judged(of_flux(s), 1);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.would_change.find("seeds"), std::string::npos) << v.would_change;
}

TEST(ClaimOne, TwoSeedsAreNotANormalError) {
  // phi* = 0.35: the phi = 0.4 point lies 0.024 above the phi = 0.46 end. Both pooled with the
  // error 0.005: four seeds show it (Welch dof 6, t = 2.45: 0.017), two seeds do not (dof 2,
  // t = 4.30: 0.030), though a normal error (1.96: 0.014) would.
  Sweep s = plain();
  s.optimum = [](double, double) { return std::pair{0.35, 0.30}; };
  s.flux_spread = 0.005 * std::sqrt(3.0);  // four seeds +-d pool to the error d / sqrt(3)
  EXPECT_EQ(judged(of_flux(s), 1).outcome, Outcome::reproduced);
  s.seeds = 2;
  s.flux_spread = 0.005;  // two seeds +-d pool to the error d
  EXPECT_EQ(judged(of_flux(s), 1).outcome, Outcome::not_resolved);
}

// Seeds asked where they would show the maximum: of each group's ends and best inner point,
// as many as the projection says; run that many, the verdict comes out reproduced. A verdict
// reached asks nothing.
TEST(ClaimOne, AsksTheSeedsThatWouldShowTheMaximumAndTheyDo) {
  Sweep s = plain();
  s.flux_spread = 0.05;
  const Verdict v = judged(of_flux(s), 1);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  const std::size_t groups = 9;
  ASSERT_EQ(v.asks.size(), 3 * groups);
  int most = 0;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_EQ(a.claim, 1);
    EXPECT_EQ(a.point.seed, 0);
    EXPECT_GT(a.seeds, s.seeds);
    EXPECT_TRUE(std::abs(a.hematocrit - 0.1) < 1e-9 || std::abs(a.hematocrit - 0.3) < 1e-9 || std::abs(a.hematocrit - 0.46) < 1e-9)
        << a.hematocrit;
    most = std::max(most, a.seeds);
  }
  EXPECT_EQ(seed_asks({v}).size(), 3 * groups);  // one per point
  s.seeds = most + most % 2;  // (an even count keeps the seeds' mean on the curve)
  const Verdict more = judged(of_flux(s), 1);
  EXPECT_EQ(more.outcome, Outcome::reproduced) << more.measured;
  EXPECT_TRUE(more.asks.empty());
}

TEST(ClaimOne, AsksNothingOfAVerdictTheBiasHoldsOpen) {
  Sweep s = plain();
  s.optimum = [](double, double) { return std::pair{0.35, 0.30}; };
  s.flux_spread = 0.001;
  Evidence e = of_flux(s);
  e.bias = quick_bias();
  EXPECT_TRUE(judged(e, 1).asks.empty());
}

// Of two verdicts asking one point, the larger ask stands.
TEST(SeedAsks, OnePerPointTheMostAsked) {
  Verdict a, b;
  results::Case c;
  c.capillary = 9;
  a.asks = {{c, 0.3, 6, 1}, {c, 0.4, 5, 1}};
  b.asks = {{c, 0.3, 8, 2}};
  const auto asks = seed_asks({a, b});
  ASSERT_EQ(asks.size(), 2u);
  EXPECT_EQ(asks[0].seeds, 8);
  EXPECT_EQ(asks[0].claim, 2);
  EXPECT_EQ(asks[1].seeds, 5);
}

// The inner point named for more seeds is the one nearest to significance, not the highest:
// a high point whose seeds scatter widely needs more seeds than a lower one they agree on.
TEST(ClaimOne, TheCandidateForMoreSeedsIsTheInnerPointNearestToSignificance) {
  const Curve c{{0.1, 0.2, 0.35, 0.46}, {{0.117, 0.0036, 1}, {0.197, 0.013, 1}, {0.225, 0.071, 1}, {0.109, 0.010, 1}}};
  const Extremum e = extremum_of(c, +1);
  EXPECT_FALSE(e.shown);
  EXPECT_DOUBLE_EQ(e.best_x, 0.2);
  EXPECT_NEAR(e.best_candidate.mean, 0.080, 1e-12);
  EXPECT_LT(seeds_needed(e.best_candidate.mean, e.best_candidate.err, 2),
            seeds_needed(0.225 - 0.117, std::hypot(0.071, 0.0036), 2));
}

TEST(ClaimOne, APeakSmallerThanTheResolutionBiasIsNotResolvedAtThisResolution) {
  Sweep s = plain();
  s.optimum = [](double, double) { return std::pair{0.35, 0.30}; };  // 4 % above the phi = 0.46 end
  s.flux_spread = 0.001;
  Evidence e = of_flux(s);
  EXPECT_EQ(judged(e, 1).outcome, Outcome::reproduced);
  e.bias = quick_bias();  // differences up to 13 % are the bias's
  const Verdict v = judged(e, 1);
  EXPECT_EQ(v.verdict(), "not resolved at this resolution") << v.measured;
  EXPECT_NE(v.would_change.find("13 %"), std::string::npos) << v.would_change;
}

TEST(ClaimOne, AFittedVertexOverRisingDataIsNotAMaximum) {
  // Qc/Q0 rising then flat within the errors: the fit can put a vertex inside, the data do not show it.
  Sweep s = plain();
  s.optimum = [](double, double) { return std::pair{0.46, 0.30}; };
  s.flux_spread = 0.003;
  const Evidence e = of_flux(s);
  const Verdict v = judged(e, 1);
  EXPECT_NE(v.outcome, Outcome::reproduced) << v.measured;
}

// ---- Claim 2: phi* moves up with eps_bar at Ca = 0.9.

Sweep moving(double phi_at_largest) {
  Sweep s = plain();
  s.optimum = [phi_at_largest](double ca, double eps) {
    return std::pair{ca == 0.9 && eps == 220.91 ? phi_at_largest : 0.3, 0.30};
  };
  s.flux_spread = 0.002;
  return s;
}

TEST(ClaimTwo, ReproducedWhenPhiStarRisesSignificantly) {
  EXPECT_EQ(judged(of_flux(moving(0.38)), 2).outcome, Outcome::reproduced);
}

TEST(ClaimTwo, NotReproducedWhenPhiStarFalls) {
  EXPECT_EQ(judged(of_flux(moving(0.22)), 2).outcome, Outcome::not_reproduced);
}

TEST(ClaimTwo, NotResolvedWhenTheShiftIsWithinTheInterval) {
  Sweep s = moving(0.305);
  s.flux_spread = 0.01;
  const Verdict v = judged(of_flux(s), 2);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// An open shift asks its seeds of every point of the two groups it compares (Ca = 0.9, eps_bar 0
// and the largest), as many as would show it; a shift shown asks none.
TEST(ClaimTwo, AsksSeedsOfBothGroupsItCompares) {
  Sweep s = moving(0.32);
  s.flux_spread = 0.01;
  const Verdict v = judged(of_flux(s), 2);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ASSERT_EQ(v.asks.size(), 2 * phis.size()) << v.measured << " | " << v.would_change;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_EQ(a.point.capillary, 0.9);
    EXPECT_TRUE(a.point.adhesion_energy == 0 || a.point.adhesion_energy == 220.91) << a.point.adhesion_energy;
    EXPECT_GT(a.seeds, s.seeds);
  }
  EXPECT_TRUE(judged(of_flux(moving(0.38)), 2).asks.empty());
}

// A peak sharper than the cubic can follow (a tent, at phi = 0.3 without adhesion and 0.22 at
// the largest eps_bar): the cubic misses the data (chi^2/dof in the hundreds); phi* comes from
// the data about the peak, 0.3 and 0.2125 (the vertex through the highest point and its
// neighbours; 0.213 at the study's hematocrits); it falls, as the cubic's would on a curve it follows.
TEST(ClaimTwo, PhiStarIsWhereTheDataPeakNotWhereTheCubicPutsIt) {
  Sweep s = moving(0.22);
  s.shape = [](double phi, double phi_star, double q_star) { return q_star * (1 - std::abs(phi - phi_star) / 0.3); };
  const Evidence e = of_flux(s);
  for (const results::FitGroup& g : e.flux_fit.groups) EXPECT_TRUE(fit_misses_its_data(g));
  const Verdict v = judged(e, 2);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
  EXPECT_NE(v.measured.find("eps_bar 0: 0.3 "), std::string::npos) << v.measured;
  EXPECT_NE(v.measured.find("eps_bar 220.91: 0.21"), std::string::npos) << v.measured;
  EXPECT_NE(v.measured.find("(the fit misses these data"), std::string::npos) << v.measured;
  EXPECT_EQ(judged(of_flux(moving(0.22)), 2).outcome, Outcome::not_reproduced);  // the cubic's own shape
}

TEST(FitMissesItsData, WhenChiSquaredPassesItsQuantile) {
  results::FitGroup g;
  g.data.resize(7);
  g.coefficients = {1, 2, 3};  // four residual dof: chi^2 at 95 % is 9.49
  g.chi2_per_dof = 2.3;
  EXPECT_FALSE(fit_misses_its_data(g));
  g.chi2_per_dof = 2.4;
  EXPECT_TRUE(fit_misses_its_data(g));
  g.coefficients.resize(7);  // no residual dof: nothing to miss
  EXPECT_FALSE(fit_misses_its_data(g));
}

TEST(ClaimTwo, AnOptimumMovedBeyondThePhiRangeCounts) {
  const Verdict v = judged(of_flux(moving(0.9)), 2);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("still rising"), std::string::npos);
}

TEST(ClaimTwo, ItsCriterionSaysWhatItComparesWith) {
  const Verdict v = judged(of_flux(moving(0.38)), 2);
  EXPECT_NE(v.criterion.find("against eps_bar = 0"), std::string::npos);
  EXPECT_NE(v.measured.find("eps_bar 0:"), std::string::npos);  // and compares with it
}

// ---- Claim 3: an optimal eps_bar that grows with Ca.

// The maximum over phi peaks in ln eps_bar at eps_star(Ca) by `height`: a parabola in ln eps_bar,
// the adhesion fit's own model (`bump`: a Gaussian in ln eps_bar instead, which that fit misses).
// Claim 2 compares eps_bar = 0 with the largest eps_bar: while a larger one's runs are still to
// come, the largest finished is not it. Here phi* falls from eps_bar = 15.1 on.
TEST(ClaimTwo, NotJudgedWhileALargerEpsBarIsStillToCome) {
  Sweep s = plain();
  s.optimum = [](double ca, double eps) { return std::pair{ca == 0.9 && eps >= 15.1 ? 0.22 : 0.3, 0.30}; };
  s.flux_spread = 0.002;
  s.eps_by_ca[0.9].pop_back();  // eps_bar = 15.1 the largest
  ASSERT_EQ(judged(of_flux(s), 2).outcome, Outcome::not_reproduced);
  s.eps_by_ca[0.9].push_back(220.91);
  const Verdict v = judged(so_far(s, waiting(0.9, 220.91, 0.46)), 2);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("Ca 0.9, lambda 1, eps_bar 220.91 (pending at phi 0.46)"), std::string::npos) << v.measured;
  EXPECT_NE(v.would_change.find("complete the 1 groups at larger eps_bar"), std::string::npos) << v.would_change;
  // With them finished it is judged.
  EXPECT_EQ(judged(of_flux(s), 2).outcome, Outcome::not_reproduced);
}

Sweep adhesive(std::map<double, double> eps_star, double height = 0.06, bool bump = false) {
  Sweep s;
  s.eps_by_ca = {{9.0, {0.0, 27.5, 53.0, 105.0, 158.0}}, {25.0, {0.0, 36.81, 73.63, 147.27, 220.91}}};
  s.optimum = [eps_star, height, bump](double ca, double eps) {
    const double l2 = eps == 0 ? 0 : std::pow(std::log(eps / eps_star.at(ca)), 2);
    const double q = eps == 0 ? 0.30 : 0.30 + height * (bump ? std::exp(-l2 / 0.5) : 1 - 2 * l2);
    return std::pair{0.3, q};
  };
  s.flux_spread = 0.002;
  return s;
}

TEST(ClaimThree, ReproducedWhenEveryCaPeaksAndTheOptimumGrows) {
  const Verdict v = judged(of_flux(adhesive({{9.0, 53.0}, {25.0, 120.0}})), 3);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("eps_bar*/Ca"), std::string::npos);
}

// The same optima as a Gaussian bump in ln eps_bar: the parabola through four energies misses it
// (chi^2/dof ~ 150), so its eps_bar* is the model's and is not compared (its error, scaled by
// that misfit from a single residual degree of freedom, would not tell either).
TEST(ClaimThree, NotResolvedWhenTheFitMissesItsFourEnergies) {
  const Evidence e = of_flux(adhesive({{9.0, 53.0}, {25.0, 120.0}}, 0.06, true));
  for (const results::FitGroup& g : e.adhesion_fit.groups) {
    EXPECT_GT(g.chi2_per_dof.value_or(0), 10.0);
    EXPECT_EQ(g.star_dof, 1.0);
  }
  const Verdict v = judged(e, 3);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("the fit misses its data"), std::string::npos) << v.measured;
  EXPECT_NE(v.would_change.find("a fit that follows the data about the peak at 2 Ca"), std::string::npos) << v.would_change;
}

// The maxima judged are where the data peak: for tent-shaped Q_c/Q_0(phi) (peaked at phi = 0.3,
// a measured point) the peak itself, 0.331 at eps_bar = 73.63, which the cubic's maximum
// undershoots.
TEST(ClaimThree, ItsMaximaAreWhereTheDataPeak) {
  Sweep s = adhesive({{9.0, 53.0}, {25.0, 120.0}});
  s.shape = [](double phi, double phi_star, double q_star) { return q_star * (1 - std::abs(phi - phi_star) / 0.3); };
  const Evidence e = of_flux(s);
  const Verdict v = judged(e, 3);
  EXPECT_NE(v.measured.find("73.63: 0.331"), std::string::npos) << v.measured;
  for (const results::FitGroup& g : e.flux_fit.groups)
    if (g.key.case_.adhesion_energy == 73.63 && g.extreme) {
      EXPECT_LT(g.extreme->mean, 0.325);
      // The adhesion fit's data are these maxima where the data peak, not the cubic's.
      ASSERT_TRUE(g.data_extreme);
      for (const results::FitGroup& a : e.adhesion_fit.groups)
        for (const results::FitPoint& p : a.data)
          if (a.key.case_.capillary == g.key.case_.capillary && p.x == 73.63) {
            EXPECT_DOUBLE_EQ(p.y, g.data_extreme->mean);
          }
    }
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

TEST(ClaimThree, NotReproducedWhenTheOptimumFallsWithCa) {
  const Verdict v = judged(of_flux(adhesive({{9.0, 105.0}, {25.0, 50.0}})), 3);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimThree, NotReproducedWhenTheMaximumFallsSteadilyWithAdhesion) {
  Sweep s = adhesive({{9.0, 53.0}, {25.0, 120.0}});
  const auto peaked = s.optimum;
  s.optimum = [peaked](double ca, double eps) {
    return ca == 25 && eps > 0 ? std::pair{0.3, 0.36 - 0.05 * std::log(eps / 36.81)} : peaked(ca, eps);
  };
  const Verdict v = judged(of_flux(s), 3);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

// A Ca whose eps_bar maxima are still to come (its eps_bar = 158 runs at phi 0.3 not finished)
// is left out: "every Ca" cannot be shown, while another Ca's steady fall still refutes.
TEST(ClaimThree, ACaStillToComeIsLeftOut) {
  const Sweep peaked = adhesive({{9.0, 53.0}, {25.0, 120.0}});
  const Verdict v = judged(so_far(peaked, waiting(9, 158, 0.3)), 3);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("1 groups left out, their eps_bar range incomplete: Ca 9, lambda 1 (eps_bar 158 left out of the hematocrit fit (pending at phi 0.3))"),
            std::string::npos) << v.measured;
  Sweep falling = peaked;
  falling.optimum = [peaked](double ca, double eps) {
    return ca == 25 && eps > 0 ? std::pair{0.3, 0.36 - 0.05 * std::log(eps / 36.81)} : peaked.optimum(ca, eps);
  };
  EXPECT_EQ(judged(so_far(falling, waiting(9, 158, 0.3)), 3).outcome, Outcome::not_reproduced);
}

TEST(ClaimThree, NotResolvedWhenThePeakIsInTheNoise) {
  Sweep s = adhesive({{9.0, 53.0}, {25.0, 120.0}}, 0.01);
  s.flux_spread = 0.02;
  const Verdict v = judged(of_flux(s), 3);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// A peak in eps_bar not shown asks seeds of every point of the hematocrit groups whose maxima
// it compares (its ends and the inner eps_bar nearest to being shown), at that Ca; that many
// show the peak.
TEST(ClaimThree, AsksTheSeedsThatWouldShowThePeak) {
  Sweep s = adhesive({{9.0, 53.0}, {25.0, 120.0}}, 0.03);
  s.flux_spread = 0.03;
  const Verdict v = judged(of_flux(s), 3);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ASSERT_FALSE(v.asks.empty()) << v.measured << " | " << v.would_change;
  int most = 0;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_EQ(a.claim, 3);
    most = std::max(most, a.seeds);
  }
  EXPECT_EQ(v.asks.size() % phis.size(), 0u);  // whole groups
  s.seeds = most + most % 2;
  const Verdict more = judged(of_flux(s), 3);
  EXPECT_EQ(more.measured.find("no peak shown"), std::string::npos) << more.measured;
}

// ---- Claim 4: the seed's numbers, under each reading.

// No adhesion: max 0.30 at every Ca; at Ca = 25 the eps_bar nearest 200 reaches `with`.
Sweep lifted(double with) {
  Sweep s = plain();
  s.optimum = [with](double ca, double eps) { return std::pair{0.3, ca == 25 && eps == 220.91 ? with : 0.30}; };
  s.flux_spread = 0.002;
  return s;
}

TEST(ClaimFour, ReproducedAtThirtyPerCent) {
  const Verdict v = judged(of_flux(lifted(0.39)), 4);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

TEST(ClaimFour, ReproducedUnderTheIntroductionsTwentyPerCent) {
  EXPECT_EQ(judged(of_flux(lifted(0.36)), 4).outcome, Outcome::reproduced);
}

// The smallest maximum without adhesion and the best with it range over every group: with one
// still to come neither reading stands.
TEST(ClaimFour, NotJudgedWhileAGroupIsStillToCome) {
  for (const double with : {0.39, 0.315}) {
    const Verdict v = judged(so_far(lifted(with), waiting(0.9, 0, 0.46)), 4);
    EXPECT_EQ(v.outcome, Outcome::not_resolved) << with << ": " << v.measured;
    EXPECT_NE(v.measured.find("Ca 0.9, lambda 1, eps_bar 0 (pending at phi 0.46)"), std::string::npos) << v.measured;
  }
}

TEST(ClaimFour, AFivePerCentGainExcludesEveryReading) {
  // +5 +- ~1 %: more than ten points from +20 %, +30 % and the cross-Ca +33 %.
  const Verdict v = judged(of_flux(lifted(0.315)), 4);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimFour, TheSameGainWithinTheResolutionBiasIsNotResolvedAtThisResolution) {
  Evidence e = of_flux(lifted(0.315));
  e.bias = quick_bias();  // 13 % of a difference can be the bias's: +5 % + 13 % reaches +20 % - 10
  EXPECT_EQ(judged(e, 4).verdict(), "not resolved at this resolution");
}

TEST(ClaimFour, AGainThatFitsAReadingButNotTheBiasIsNotResolvedAtThisResolution) {
  // +11 %: within ten points of +20 % and significant, but a 13 % bias width could make it.
  Evidence e = of_flux(lifted(0.333));
  EXPECT_EQ(judged(e, 4).outcome, Outcome::reproduced);
  e.bias = quick_bias();
  const Verdict v = judged(e, 4);
  EXPECT_EQ(v.verdict(), "not resolved at this resolution") << v.measured;
  EXPECT_NE(v.would_change.find("a finer R0"), std::string::npos) << v.would_change;
}

TEST(ClaimFour, NotResolvedWhenTheGainsIntervalIsWide) {
  Sweep s = lifted(0.37);
  s.flux_spread = 0.08;
  const Verdict v = judged(of_flux(s), 4);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_TRUE(v.asks.empty()) << v.would_change;  // more than 64 seeds: none asked
}

// Where fewer would do, it asks them of the two Ca = 25 groups of its gain, eps_bar 0 and the
// one nearest 220.91.
TEST(ClaimFour, AsksTheSeedsThatWouldNarrowTheGain) {
  Sweep s = lifted(0.37);
  s.flux_spread = 0.06;
  const Verdict v = judged(of_flux(s), 4);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ASSERT_EQ(v.asks.size(), 2 * phis.size()) << v.would_change;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_EQ(a.point.capillary, 25);
    EXPECT_TRUE(a.point.adhesion_energy == 0 || a.point.adhesion_energy == 220.91) << a.point.adhesion_energy;
  }
}

TEST(ClaimFour, ASmallestMaximumFarFromPointThreeIsNotReproduced) {
  Sweep s = lifted(0.65);
  s.optimum = [](double ca, double eps) { return std::pair{0.3, ca == 25 && eps == 220.91 ? 0.65 : 0.50}; };
  const Verdict v = judged(of_flux(s), 4);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

// ---- Claim 5: [eta] lowered by adhesion, then raised.

Sweep viscous(std::function<double(double eps)> eta, double spread = 0.02) {
  Sweep s = plain();
  s.eps_by_ca = {{25.0, {0.0, 36.81, 73.63, 147.27, 220.91}}};
  s.eta = [eta](double, double eps, double) { return eta(eps); };
  s.eta_spread = spread;
  return s;
}

TEST(ClaimFive, ReproducedWhenEveryPointDipsByHalfThenRises) {
  const Verdict v = judged(of_flux(viscous([](double e) { return e == 0 ? 4.0 : e < 100 ? 2.0 : 5.0; })), 5);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

TEST(ClaimFive, NotReproducedWhenViscosityRisesSteadilyWithAdhesion) {
  const Verdict v = judged(of_flux(viscous([](double e) { return 3.0 + e / 50; })), 5);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimFive, NotReproducedWhenViscosityFallsSteadily) {
  EXPECT_EQ(judged(of_flux(viscous([](double e) { return 5.0 - e / 60; })), 5).outcome, Outcome::not_reproduced);
}

TEST(ClaimFive, NotReproducedWhenTheDipFallsFarShortOfHalf) {
  // A 10 % dip: its interval far below 50 % - 20 points.
  EXPECT_EQ(judged(of_flux(viscous([](double e) { return e == 0 ? 4.0 : e < 100 ? 3.6 : 5.0; })), 5).outcome,
            Outcome::not_reproduced);
}

TEST(ClaimFive, ADipWithinTheResolutionBiasIsNotResolvedAtThisResolution) {
  Evidence e = of_flux(viscous([](double x) { return x == 0 ? 4.0 : x < 100 ? 3.2 : 5.0; }));  // a 20 % dip
  e.bias = quick_bias();  // [eta] differences up to 30 % are the bias's
  EXPECT_EQ(judged(e, 5).verdict(), "not resolved at this resolution");
}

// A (Ca, phi) point still waiting for an eps_bar is not judged; it counts against either share.
TEST(ClaimFive, APointStillToComeCountsAgainstEitherReading) {
  const Verdict dips = judged(so_far(viscous([](double e) { return e == 0 ? 4.0 : e < 100 ? 2.0 : 5.0; }), waiting(25, 220.91, 0.46)), 5);
  EXPECT_EQ(dips.outcome, Outcome::not_resolved) << dips.measured;
  EXPECT_NE(dips.measured.find("4 of 4 (Ca, phi) points dip"), std::string::npos) << dips.measured;
  EXPECT_NE(dips.measured.find("Ca 25, lambda 1, phi 0.46 (pending at eps_bar 220.91)"), std::string::npos) << dips.measured;
  // Four of five monotonic points are at least half of them, whatever the fifth does.
  const Verdict rises = judged(so_far(viscous([](double e) { return 3.0 + e / 50; }), waiting(25, 220.91, 0.46)), 5);
  EXPECT_EQ(rises.outcome, Outcome::not_reproduced) << rises.measured;
}

TEST(ClaimFive, NotResolvedWhenTheSeedsScatter) {
  const Verdict v = judged(of_flux(viscous([](double e) { return e == 0 ? 4.0 : e < 100 ? 2.0 : 5.0; }, 1.5)), 5);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// A dip the means draw but the seeds do not show asks seeds of its three points (eps_bar = 0,
// the lowest, the largest); that many seeds show it.
TEST(ClaimFive, AsksTheSeedsThatWouldShowTheDipAndTheyDo) {
  Sweep s = viscous([](double e) { return e == 0 ? 4.0 : e < 100 ? 2.0 : 5.0; }, 1.5);
  const Verdict v = judged(of_flux(s), 5);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ASSERT_EQ(v.asks.size(), 3 * phis.size()) << v.would_change;
  int most = 0;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_TRUE(a.point.adhesion_energy == 0 || a.point.adhesion_energy == 36.81 || a.point.adhesion_energy == 220.91)
        << a.point.adhesion_energy;
    most = std::max(most, a.seeds);
  }
  s.seeds = most + most % 2;
  EXPECT_EQ(judged(of_flux(s), 5).outcome, Outcome::reproduced) << judged(of_flux(s), 5).measured;
}

// ---- Claim 6: a minimum of [eta](eps_bar) at phi = 0.46 that moves with Ca.

Sweep dense_minimum(std::map<double, double> eps_star, double depth = 1.0, double spread = 0.02) {
  Sweep s = adhesive({{9.0, 53.0}, {25.0, 120.0}});
  s.eta = [eps_star, depth](double ca, double eps, double) {
    return eps == 0 ? 4.0 : 3.0 + depth * std::pow(std::log(eps / eps_star.at(ca)), 2);
  };
  s.eta_spread = spread;
  return s;
}

TEST(ClaimSix, ReproducedWhenEachCaHasAMinimumAndTheyDiffer) {
  const Verdict v = judged(of_flux(dense_minimum({{9.0, 53.0}, {25.0, 147.0}})), 6);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

// A Ca at phi = 0.46 still waiting for an eps_bar is left out: "every Ca" cannot be shown, while
// another Ca's monotonic [eta] still refutes.
TEST(ClaimSix, ACaStillToComeIsLeftOut) {
  const Verdict v = judged(so_far(dense_minimum({{9.0, 53.0}, {25.0, 147.0}}), waiting(9, 158, 0.46)), 6);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("Ca 9, lambda 1, phi 0.46 (pending at eps_bar 158)"), std::string::npos) << v.measured;
  EXPECT_EQ(judged(so_far(dense_minimum({{9.0, 53.0}, {25.0, 5000.0}}), waiting(9, 158, 0.46)), 6).outcome,
            Outcome::not_reproduced);
}

TEST(ClaimSix, NotReproducedWhenViscosityIsMonotonicAtSomeCa) {
  const Verdict v = judged(of_flux(dense_minimum({{9.0, 53.0}, {25.0, 5000.0}})), 6);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

// The same minima as narrow wells in ln eps_bar, which the parabola misses: compared where the
// data dip (53 and 147.27, measured energies), so the verdict stands.
TEST(ClaimSix, MinimaAreWhereTheDataDipWhereTheFitMisses) {
  Sweep s = dense_minimum({{9.0, 53.0}, {25.0, 147.0}});
  s.eta = [](double ca, double eps, double) {
    const double star = ca == 9.0 ? 53.0 : 147.0;
    return eps == 0 ? 4.0 : 4.0 - 1.5 * std::exp(-std::pow(std::log(eps / star), 2) / 0.1);
  };
  const Verdict v = judged(of_flux(s), 6);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("the fit misses its data"), std::string::npos) << v.measured;
  EXPECT_NE(v.measured.find("Ca 9: 53"), std::string::npos) << v.measured;
}

TEST(ClaimSix, NotResolvedWhenTheMinimaCannotBeTold) {
  const Verdict v = judged(of_flux(dense_minimum({{9.0, 53.0}, {25.0, 147.0}}, 0.05, 0.5)), 6);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// A minimum not shown asks seeds of its ends and its inner point nearest to being shown, at
// phi = 0.46; that many seeds show it.
TEST(ClaimSix, AsksTheSeedsThatWouldShowAMinimumAndTheyDo) {
  Sweep s = dense_minimum({{9.0, 53.0}, {25.0, 147.0}}, 1.0, 0.9);
  const Verdict v = judged(of_flux(s), 6);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ASSERT_FALSE(v.asks.empty()) << v.measured << " | " << v.would_change;
  int most = 0;
  std::set<double> asked;
  for (const results::SeedAsk& a : v.asks) {
    EXPECT_NEAR(a.hematocrit, 0.46, 1e-9);
    most = std::max(most, a.seeds);
    asked.insert(a.point.capillary);
  }
  // Ca 9's well is deep enough for a few more seeds; Ca 25's, its minimum near the largest
  // eps_bar, would need more than 64 and asks none.
  EXPECT_EQ(asked, std::set<double>{9.0});
  EXPECT_NE(v.measured.find("Ca 9: 53 ± 14 [12.5, 93.5] (no minimum shown by the data)"), std::string::npos) << v.measured;
  s.seeds = most + most % 2;
  const Verdict more = judged(of_flux(s), 6);
  EXPECT_NE(more.measured.find("Ca 9: 53 ± 3.5 [42.4, 63.6] (minimum 14 % below the nearer end)"), std::string::npos) << more.measured;
}

// ---- Claim 7: shear thinning, merging at lambda = 1, apart at lambda = 10.

std::vector<results::Average> capillary_sweep(std::map<std::pair<double, double>, std::pair<double, double>> ends, double spread = 0.005,
                                              int seeds = 4) {
  std::vector<results::Average> out;
  for (const auto& [key, values] : ends)
    for (const auto& [ca, value] : {std::pair{0.9, values.first}, std::pair{90.0, values.second}})
      for (int s = 1; s <= seeds; ++s) {
        json a = run(ca, key.second, 0.4, s, key.first);
        a["relative_viscosity"] = estimate(value + jitter(s) * spread, 0.002);
        out.push_back(testing::average(a));
      }
  return out;
}

// (lambda, eps_bar) -> eta_eff/eta0 at Ca = 0.9 and 90.
std::map<std::pair<double, double>, std::pair<double, double>> thinning() {
  return {{{1.0, 0.0}, {1.9, 1.50}}, {{1.0, 220.91}, {2.3, 1.51}}, {{10.0, 0.0}, {2.4, 1.9}}, {{10.0, 220.91}, {3.2, 2.6}}};
}

TEST(ClaimSeven, ReproducedWhenAllThinLambdaOneMergesAndLambdaTenDoesNot) {
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(thinning());
  const Verdict v = judged(e, 7);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

TEST(ClaimSeven, NotReproducedWhenACurveThickens) {
  auto ends = thinning();
  ends[{1.0, 0.0}] = {1.5, 1.9};
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(ends);
  EXPECT_EQ(judged(e, 7).outcome, Outcome::not_reproduced);
}

TEST(ClaimSeven, NotReproducedWhenLambdaOneCurvesStayApart) {
  auto ends = thinning();
  ends[{1.0, 220.91}] = {2.3, 1.9};
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(ends);
  EXPECT_EQ(judged(e, 7).outcome, Outcome::not_reproduced);
}

TEST(ClaimSeven, AMergingNotShownWithinItsMarginIsNotResolved) {
  // The lambda = 1 curves 1.50 and 1.51 at Ca = 90, but the seeds scatter by 0.06: the
  // difference's interval is wider than the 5 % margin.
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(thinning(), 0.06);
  const Verdict v = judged(e, 7);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// A curve that does not fall significantly asks seeds of its two ends, as many as would show
// the fall as measured: the four-seed sweep with the same spread but that many seeds shows it.
TEST(ClaimSeven, AsksTheSeedsThatWouldShowAFall) {
  auto ends = thinning();
  ends[{10.0, 0.0}] = {2.4, 2.3};
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(ends, 0.06);
  const Verdict v = judged(e, 7);
  ASSERT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  const auto of_curve = [](const Verdict& x) {
    int asked = 0;
    for (const results::SeedAsk& a : x.asks)
      if (a.point.viscosity_contrast == 10 && a.point.adhesion_energy == 0) {
        EXPECT_TRUE(a.point.capillary == 0.9 || a.point.capillary == 90) << a.point.capillary;
        asked = a.seeds;
      }
    return asked;
  };
  const int asked = of_curve(v);
  ASSERT_GT(asked, 4);
  e.capillary_runs = capillary_sweep(ends, 0.06, asked + asked % 2);
  EXPECT_EQ(of_curve(judged(e, 7)), 0);  // shown now
}

// A point of one finished seed with more to come is still to come, not judged on its block
// error; of two finished seeds it is judged while the rest run.
TEST(ClaimSeven, APointOfOneSeedWithMoreToComeIsStillToCome) {
  const auto with_pending = [](long finished) {
    Evidence e = evidence();
    e.capillary_runs = capillary_sweep(thinning());
    still_to_come(e.capillary_runs, e.capillary_pending, [finished](const results::Average& a) {
      return a.case_.viscosity_contrast == 1 && a.case_.adhesion_energy == 220.91 && a.case_.capillary == 90 && a.case_.seed > finished;
    });
    return judged(e, 7);
  };
  const Verdict one = with_pending(1);
  EXPECT_EQ(one.outcome, Outcome::not_resolved) << one.measured;
  EXPECT_NE(one.measured.find("1 points still to come: Ca 90, lambda 1, eps_bar 220.91, phi 0.40"), std::string::npos) << one.measured;
  EXPECT_EQ(with_pending(2).outcome, Outcome::reproduced) << with_pending(2).measured;
}

// Merged and apart exclude each other: a lambda = 1 curve 3 % above the curve without adhesion,
// shown within the 5 % margin, is merged and not apart, even with no bias to exceed; a lambda =
// 10 curve significantly but only 2 % apart is not shown apart.
TEST(ClaimSeven, ACurveWithinTheMarginIsNeverApart) {
  auto ends = thinning();
  ends[{1.0, 220.91}] = {2.3, 1.545};
  ends[{10.0, 220.91}] = {3.2, 1.9};
  Evidence e = evidence();
  e.capillary_runs = capillary_sweep(ends);
  Verdict v = judged(e, 7);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.would_change.find("1 of 1 lambda = 1 curves shown merged"), std::string::npos) << v.would_change;
  ends[{10.0, 220.91}] = {3.2, 1.94};
  e.capillary_runs = capillary_sweep(ends);
  v = judged(e, 7);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  ends[{10.0, 220.91}] = {3.2, 2.6};
  e.capillary_runs = capillary_sweep(ends);
  EXPECT_EQ(judged(e, 7).outcome, Outcome::reproduced);
}

// Points still to come: every curve is not shown, so it cannot read reproduced; a curve that
// thickens still refutes; curves apart at Ca = 25 do not while Ca = 90 is to come.
TEST(ClaimSeven, PointsStillToComeBlockWhatTheyCouldChange) {
  Evidence e = evidence();
  auto merging = thinning();
  merging[{1.0, 220.91}] = {2.3, 1.50};  // merged at Ca = 90 and not apart
  e.capillary_runs = capillary_sweep(merging);
  ASSERT_EQ(judged(e, 7).outcome, Outcome::reproduced);
  still_to_come(e.capillary_runs, e.capillary_pending, [](const results::Average& a) {
    return a.case_.viscosity_contrast == 10 && a.case_.adhesion_energy == 220.91 && a.case_.capillary == 90;
  });
  Verdict v = judged(e, 7);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("1 points still to come: Ca 90, lambda 10, eps_bar 220.91, phi 0.40"), std::string::npos) << v.measured;
  auto ends = thinning();
  ends[{1.0, 0.0}] = {1.5, 1.9};
  Evidence thick = evidence();
  thick.capillary_runs = capillary_sweep(ends);
  still_to_come(thick.capillary_runs, thick.capillary_pending, [](const results::Average& a) { return a.case_.viscosity_contrast == 10; });
  EXPECT_EQ(judged(thick, 7).outcome, Outcome::not_reproduced);
  // lambda = 1 apart at Ca = 25, the largest finished, with Ca = 90 to come.
  Evidence apart = evidence();
  apart.capillary_runs = capillary_sweep(thinning());
  for (int k = 1; k <= 4; ++k)
    for (const auto& [eps, eta] : {std::pair{0.0, 1.6}, std::pair{220.91, 2.0}}) {
      json a = run(25, eps, 0.4, k, 1.0);
      a["relative_viscosity"] = estimate(eta + jitter(k) * 0.005, 0.002);
      apart.capillary_runs.push_back(testing::average(a));
    }
  const auto ninety = [](const results::Average& a) { return a.case_.viscosity_contrast == 1 && a.case_.capillary == 90; };
  Evidence finished = apart;
  std::erase_if(finished.capillary_runs, ninety);
  EXPECT_EQ(judged(finished, 7).outcome, Outcome::not_reproduced);  // Ca = 25 the largest: apart there
  still_to_come(apart.capillary_runs, apart.capillary_pending, ninety);
  v = judged(apart, 7);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

// ---- Claims 8 and 10: break-ups against a threshold made from the bonds-free rate.

// Four seeds of one point, each with `events` break-ups over 100 steady strain units.
std::vector<results::Average> counted(double ca, double eps, double phi, double lambda, std::vector<int> events, double strain = 110) {
  std::vector<results::Average> out;
  for (std::size_t s = 0; s < events.size(); ++s) {
    json a = run(ca, eps, phi, static_cast<int>(s + 1), lambda, strain);
    a["aggregation"]["breakups_per_strain"] = events[s] / (strain - 10);
    out.push_back(testing::average(a));
  }
  return out;
}

void add(std::vector<results::Average>& to, const std::vector<results::Average>& more) { to.insert(to.end(), more.begin(), more.end()); }

// The dense point: no bonds 100 a run (rate 1.0), physiological `physiological` a run, the
// strongest `strong`.
Evidence dense(int physiological, int strong, int baseline = 100, double strain = 110) {
  Evidence e = evidence();
  add(e.dense_runs, counted(25, 0.0, 0.46, 1.0, {baseline, baseline, baseline, baseline}, strain));
  add(e.dense_runs, counted(25, 36.81, 0.46, 1.0, {physiological, physiological, physiological, physiological}, strain));
  add(e.dense_runs, counted(25, 1060.37, 0.46, 1.0, {strong, strong, strong, strong}, strain));
  return e;
}

TEST(ClaimTen, ReproducedWhenPhysiologicalBondsBreakAndStrongOnesDoNot) {
  const Verdict v = judged(dense(30, 0), 10);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("1/20 of 1 without bonds"), std::string::npos) << v.measured;
}

TEST(ClaimTen, NotReproducedWhenPhysiologicalAggregatesNeverBreak) {
  EXPECT_EQ(judged(dense(0, 0), 10).outcome, Outcome::not_reproduced);
}

TEST(ClaimTen, NotReproducedWhenStrongAggregatesBreakOften) {
  EXPECT_EQ(judged(dense(30, 30), 10).outcome, Outcome::not_reproduced);
}

TEST(ClaimTen, NotResolvedInsideTheThresholdsPlausibleRange) {
  // 5 a run: 0.05 +- 0.014 (20 in 400 strain units: U(20) = 30.9) against 0.05 [0.0225, 0.11].
  const Verdict v = judged(dense(5, 0), 10);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

TEST(ClaimTen, AVerdictThatFlipsWithinThePlausibleRangeSaysSo) {
  // 9 a run: 0.09 +- 0.018 (36 in 400 strain units: U(36) = 49.8), above the central 0.05, not
  // above the range's 0.11.
  const Verdict v = judged(dense(9, 0), 10);
  EXPECT_EQ(v.outcome, Outcome::not_resolved);
  EXPECT_NE(v.would_change.find("1 on the seed's side of the central threshold"), std::string::npos) << v.would_change;
}

TEST(ClaimTen, TheThresholdFollowsTheBondsFreeBaseline) {
  // Physiological 30 a run is reversible against a baseline of 100, not against one of 400.
  EXPECT_EQ(judged(dense(30, 0, 100), 10).outcome, Outcome::reproduced);
  EXPECT_EQ(judged(dense(30, 0, 400), 10).outcome, Outcome::not_resolved);
  // Without a baseline the fixed 0.05 [0.025, 0.1] holds.
  Evidence e = dense(30, 0);
  std::erase_if(e.dense_runs, [](const results::Average& a) { return a.case_.adhesion_energy == 0.0; });
  const Verdict v = judged(e, 10);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("fixed 0.05"), std::string::npos);
}

// A bonds-free baseline not significantly above zero (dilute cells that rarely meet) gives no
// threshold: a range reaching zero that no rate could lie below. The fixed one holds instead,
// so the seed's irreversible cases can be shown.
TEST(ClaimTen, ABaselineWithoutBreakUpsFallsBackToTheFixedThreshold) {
  Evidence e = dense(30, 0);
  add(e.flux_runs, counted(25, 0.0, 0.2, 1.0, {0, 0, 0, 0}));
  for (const double eps : shipped().seed_reversible) add(e.flux_runs, counted(25, eps, 0.2, 1.0, {30, 30, 30, 30}));
  for (const double eps : shipped().seed_irreversible) add(e.flux_runs, counted(25, eps, 0.2, 1.0, {0, 0, 0, 0}));
  const Verdict v = judged(e, 10);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("fixed 0.05 a strain unit: the bonds-free rate, 0 break-ups in 400 strain units, is not significantly above zero"),
            std::string::npos)
      << v.measured;
  // One break-up in all is not significantly above zero either; eight are, and set the threshold.
  std::erase_if(e.flux_runs, [](const results::Average& a) { return a.case_.adhesion_energy == 0.0; });
  add(e.flux_runs, counted(25, 0.0, 0.2, 1.0, {1, 0, 0, 0}));
  EXPECT_NE(judged(e, 10).measured.find("the bonds-free rate, 1 break-ups in 400"), std::string::npos);
  std::erase_if(e.flux_runs, [](const results::Average& a) { return a.case_.adhesion_energy == 0.0; });
  add(e.flux_runs, counted(25, 0.0, 0.2, 1.0, {2, 2, 2, 2}));
  EXPECT_NE(judged(e, 10).measured.find("1/20 of 0.02 without bonds"), std::string::npos) << judged(e, 10).measured;
}

TEST(ClaimTen, TheSeedsOwnCasesAreJudgedToo) {
  Evidence e = dense(30, 0);
  add(e.flux_runs, counted(25, 0.0, 0.2, 1.0, {100, 100, 100, 100}));
  for (const double eps : shipped().seed_reversible) add(e.flux_runs, counted(25, eps, 0.2, 1.0, {30, 30, 30, 30}));
  for (const double eps : shipped().seed_irreversible) add(e.flux_runs, counted(25, eps, 0.2, 1.0, {0, 0, 0, 0}));
  EXPECT_EQ(judged(e, 10).outcome, Outcome::reproduced);
  // The seed's 147.27 breaking up refutes it, whatever the dense point says.
  std::erase_if(e.flux_runs, [](const results::Average& a) { return a.case_.adhesion_energy == 147.27; });
  add(e.flux_runs, counted(25, 147.27, 0.2, 1.0, {30, 30, 30, 30}));
  const Verdict v = judged(e, 10);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
  EXPECT_NE(v.measured.find("phi 0.2, eps_bar 147.27 (the seed: irreversible)"), std::string::npos);
}

// A case still to come: a larger dense energy, or one of the seed's own cases. "Every case" is
// not shown; a contradicted case still refutes.
TEST(ClaimTen, ACaseStillToComeBlocksReproducedOnly) {
  Evidence e = dense(30, 0);
  ASSERT_EQ(judged(e, 10).outcome, Outcome::reproduced);
  add(e.dense_pending, counted(25, 2120.74, 0.46, 1.0, {0}));
  Verdict v = judged(e, 10);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("1 points still to come: Ca 25, lambda 1, eps_bar 2120.74, phi 0.46"), std::string::npos) << v.measured;
  Evidence seeds = dense(30, 0);
  add(seeds.flux_pending, counted(25, 147.27, 0.2, 1.0, {0}));
  EXPECT_EQ(judged(seeds, 10).outcome, Outcome::not_resolved);
  add(seeds.flux_pending, counted(25, 5.2, 0.2, 1.0, {0}));  // not one of the seed's cases
  EXPECT_NE(judged(seeds, 10).measured.find("1 points still to come"), std::string::npos);
  Evidence never = dense(0, 0);
  add(never.dense_pending, counted(25, 2120.74, 0.46, 1.0, {0}));
  EXPECT_EQ(judged(never, 10).outcome, Outcome::not_reproduced);
}

// No break-up in any seed: the seeds' counts add, so eight runs of 28 steady strain units bound
// the rate by the Poisson limit of none in 224 (3.69/224 = 0.0165), below the threshold's
// 0.0225; four such runs (3.69/112 = 0.033) do not. Flooring each run's count at one would put
// eight runs' upper end at 0.025 and never show it.
TEST(ClaimTen, NoBreakUpInManySeedsIsOneCountOfNone) {
  const auto strong = [](int runs) {
    Evidence e = evidence();
    add(e.dense_runs, counted(25, 0.0, 0.46, 1.0, std::vector<int>(4, 100)));
    add(e.dense_runs, counted(25, 36.81, 0.46, 1.0, std::vector<int>(4, 30)));
    add(e.dense_runs, counted(25, 1060.37, 0.46, 1.0, std::vector<int>(static_cast<std::size_t>(runs), 0), 38));
    return judged(e, 10);
  };
  const Verdict eight = strong(8);
  EXPECT_EQ(eight.outcome, Outcome::reproduced) << eight.measured;
  EXPECT_NE(eight.measured.find("0 ± 0.0084"), std::string::npos) << eight.measured;  // 3.689 / (1.96 * 224)
  const Verdict four = strong(4);
  EXPECT_EQ(four.outcome, Outcome::not_resolved) << four.measured;
  // It asks the seeds that would show it: 3.69 / (28 n) below 0.0225 from n = 6, which do.
  EXPECT_NE(four.would_change.find("the nearest to a verdict, Ca 25, eps_bar 1060.37, phi 0.46, would need 6 seeds"), std::string::npos)
      << four.would_change;
  ASSERT_EQ(four.asks.size(), 1u);
  EXPECT_EQ(four.asks[0].point.adhesion_energy, 1060.37);
  EXPECT_EQ(four.asks[0].seeds, 6);
  EXPECT_EQ(strong(6).outcome, Outcome::reproduced);
  EXPECT_EQ(strong(5).outcome, Outcome::not_resolved);
}

// No break-up where no aggregate formed (every run's aggregated fraction zero) says nothing of
// the bonds: not irreversible, and no seeds asked for it.
TEST(ClaimTen, NoBreakUpWithoutAggregatesIsNotIrreversible) {
  const auto strong = [](double fraction) {
    Evidence e = evidence();
    add(e.dense_runs, counted(25, 0.0, 0.46, 1.0, std::vector<int>(4, 100)));
    add(e.dense_runs, counted(25, 36.81, 0.46, 1.0, std::vector<int>(4, 30)));
    for (results::Average a : counted(25, 1060.37, 0.46, 1.0, std::vector<int>(8, 0), 38)) {
      a.aggregation.aggregated_fraction = results::Estimate{fraction, 0.01, std::nullopt};
      e.dense_runs.push_back(a);
    }
    return judged(e, 10);
  };
  EXPECT_EQ(strong(0.9).outcome, Outcome::reproduced);
  const Verdict none = strong(0.0);
  EXPECT_EQ(none.outcome, Outcome::not_resolved) << none.measured;
  EXPECT_NE(none.measured.find("8 runs, no aggregate formed"), std::string::npos) << none.measured;
  EXPECT_TRUE(none.asks.empty());
  EXPECT_NEAR(poisson_upper(0), 3.6889, 1e-4);
  EXPECT_NEAR(poisson_upper(10), 18.390, 1e-3);  // Garwood's table
}

// Seeds that disagree: the physiological point breaks up 10, 30, 10, 30 times over 100 steady
// strain units each. Their spread (0.2 ± 0.058, sd 0.115 over two) outweighs the counting error
// of 80 in 400 (0.025), so the interval is Student's t at 3 dof: [0.016, 0.38], not above the
// threshold's 0.11 (1/10 of the bonds-free 1.0's upper end 1.10). The seeds it asks are those at
// which that spread's t interval clears 0.11: t(k - 1) 0.115 / sqrt(k) < 0.09 from k = 9
// (2.306 / 3 = 0.769 against 0.777; at 8, 2.365 / 2.83 = 0.836), the counting error there (180
// in 900: 0.016) still the smaller.
TEST(ClaimTen, ScatteredSeedsAskWhatTheirSpreadNeeds) {
  Evidence e = evidence();
  add(e.dense_runs, counted(25, 0.0, 0.46, 1.0, std::vector<int>(4, 100)));
  add(e.dense_runs, counted(25, 36.81, 0.46, 1.0, {10, 30, 10, 30}));
  add(e.dense_runs, counted(25, 1060.37, 0.46, 1.0, std::vector<int>(4, 0)));
  const Verdict v = judged(e, 10);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("0.2 ± 0.058 [0.0163, 0.384] (80 break-ups in 400 strain units, 4 runs)"), std::string::npos) << v.measured;
  ASSERT_EQ(v.asks.size(), 1u);
  EXPECT_EQ(v.asks[0].point.adhesion_energy, 36.81);
  EXPECT_EQ(v.asks[0].seeds, 9);
  // Run with the mean kept and about that spread: eight seeds of 9 and 31 (sd 0.118) reach down
  // to 0.2 - 2.365 0.118 / sqrt(8) = 0.102, below 0.11; nine with a 20 among them (sd 0.110) to
  // 0.2 - 2.306 0.110 / 3 = 0.115, above it: reversible, and the claim reproduced.
  const auto physiological = [&](std::vector<int> events) {
    Evidence f = evidence();
    add(f.dense_runs, counted(25, 0.0, 0.46, 1.0, std::vector<int>(4, 100)));
    add(f.dense_runs, counted(25, 36.81, 0.46, 1.0, events));
    add(f.dense_runs, counted(25, 1060.37, 0.46, 1.0, std::vector<int>(4, 0)));
    return judged(f, 10).outcome;
  };
  EXPECT_EQ(physiological({9, 31, 9, 31, 9, 31, 9, 31}), Outcome::not_resolved);
  EXPECT_EQ(physiological({9, 31, 9, 31, 9, 31, 9, 31, 20}), Outcome::reproduced);
}

TEST(ClaimTen, ShortRunsGiveNoVerdict) {
  const Verdict v = judged(dense(30, 0, 100, 25), 10);
  EXPECT_EQ(v.outcome, Outcome::no_verdict);
  EXPECT_EQ(v.verdict(), "no verdict");
}

// Claim 8: lambda = 10 at Ca = 25 with its fits, against lambda = 1's; `events` per run at
// every adhesive point but (eps_bar, phi) = (36.81, 0.3), which gets `physiological`.
Evidence lambda_ten(int physiological, double q10 = 0.22, double strain = 110) {
  Sweep one = plain();
  one.eps_by_ca = {{25.0, {0.0, 36.81, 73.63, 147.27, 220.91}}};
  one.flux_spread = 0.002;
  Sweep ten = one;
  ten.lambda = 10.0;
  ten.strain = strain;
  ten.optimum = [q10](double, double) { return std::pair{0.3, q10}; };
  Evidence e = of_flux(one);
  for (results::Average& a : e.flux_runs) a.aggregation.breakups_per_strain = 0.3;  // reversible at lambda = 1
  e.lambda10_runs = ten.runs();
  for (results::Average& a : e.lambda10_runs) {
    const double eps = a.case_.adhesion_energy, phi = a.hematocrit;
    const int n = eps == 0 ? 100 : eps == 36.81 && phi == 0.3 ? physiological : 0;
    a.aggregation.breakups_per_strain = n / (strain - 10);
  }
  e.lambda10_fit = fit::optimal_hematocrit(e.lambda10_runs);
  return e;
}

TEST(ClaimEight, ReproducedWhenNoLambdaTenAggregateBreaksAndTheFluxDrops) {
  const Verdict v = judged(lambda_ten(0), 8);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

// A point where no aggregate formed (aggregated fraction zero in every run) has no bonds to
// judge: it is left out of "every point", neither irreversible nor open.
TEST(ClaimEight, APointWithoutAggregatesIsNotJudged) {
  Evidence e = lambda_ten(0);
  for (results::Average& a : e.lambda10_runs)
    a.aggregation.aggregated_fraction = results::Estimate{a.hematocrit == 0.1 && a.case_.adhesion_energy > 0 ? 0.0 : 0.8, 0.01, std::nullopt};
  const Verdict v = judged(e, 8);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("16 of 16 adhesive lambda = 10 points irreversible, 0 reversible (4 more without an aggregate, not judged)"),
            std::string::npos)
      << v.measured;
}

TEST(ClaimEight, NotReproducedWhenThePhysiologicalAggregatesBreakUp) {
  EXPECT_EQ(judged(lambda_ten(30), 8).outcome, Outcome::not_reproduced);
}

TEST(ClaimEight, NotResolvedNearTheThreshold) {
  EXPECT_EQ(judged(lambda_ten(5), 8).outcome, Outcome::not_resolved);
}

TEST(ClaimEight, NotReproducedWhenTheFluxRisesAtLambdaTen) {
  EXPECT_EQ(judged(lambda_ten(0, 0.40), 8).outcome, Outcome::not_reproduced);
}

// An adhesive lambda = 10 point still to come: "every point" is not shown; a point that breaks
// up still refutes.
TEST(ClaimEight, APointStillToComeBlocksReproducedOnly) {
  const auto dense_strong = [](const results::Average& a) { return a.case_.adhesion_energy == 147.27 && a.hematocrit == 0.46; };
  Evidence e = lambda_ten(0);
  still_to_come(e.lambda10_runs, e.lambda10_pending, dense_strong);
  const Verdict v = judged(e, 8);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("1 points still to come: Ca 25, lambda 10, eps_bar 147.27, phi 0.46"), std::string::npos) << v.measured;
  Evidence breaks = lambda_ten(30);
  still_to_come(breaks.lambda10_runs, breaks.lambda10_pending, dense_strong);
  EXPECT_EQ(judged(breaks, 8).outcome, Outcome::not_reproduced);
}

TEST(ClaimEight, ShortRunsGiveNoVerdict) {
  EXPECT_EQ(judged(lambda_ten(0, 0.22, 25), 8).outcome, Outcome::no_verdict);
}

// ---- Claim 9: three peaks without adhesion, one central crowd with strong adhesion.

// A profile on `rows` rows: Gaussians at `peaks` (y/W) of width `width`, none within 0.08 W of
// a wall; seed k adds `noise` times a row-alternating pattern.
results::Profile profile(int rows, std::vector<double> peaks, double width, double noise, int seed) {
  std::vector<double> y, phi, err;
  for (int j = 0; j < rows; ++j) {
    const double yj = (j + 0.5) / rows;
    double v = 0;
    for (const double p : peaks) v += 0.5 * std::exp(-std::pow((yj - p) / width, 2));
    if (yj < 0.08 || yj > 0.92) v = 0;
    v += noise * jitter(seed) * std::sin(17.0 * j + seed);
    y.push_back(yj);
    phi.push_back(std::max(v, 0.0));
    err.push_back(0.01);
  }
  return {y, phi, err};
}

Evidence peaked(std::vector<double> without, std::vector<double> with, double noise = 0.005, int rows = 60, double with_width = 0.15) {
  Evidence e = evidence();
  for (int s = 1; s <= 4; ++s) {
    results::Average a = testing::average(run(25, 0.0, 0.46, s)), b = testing::average(run(25, 1060.37, 0.46, s));
    a.concentration_profile = profile(rows, without, 0.06, noise, s);
    b.concentration_profile = profile(rows, with, with_width, noise, s);
    e.dense_runs.push_back(a);
    e.dense_runs.push_back(b);
  }
  return e;
}

TEST(ClaimNine, ReproducedWithThreePeaksThenACentralCrowd) {
  const Verdict v = judged(peaked({0.2, 0.5, 0.8}, {0.5}), 9);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
}

// A larger energy still to come is the claim's large end: the one judged is not it, so neither
// its peaks nor its central share decide; eps_bar = 0's own peaks still refute.
TEST(ClaimNine, ALargerEnergyStillToComeLeavesOnlyTheBondsFreeEndToRefute) {
  const auto larger = [](Evidence e) {
    e.dense_pending.push_back(testing::average(run(25, 2120.74, 0.46, 1)));
    return e;
  };
  const Verdict v = judged(larger(peaked({0.2, 0.5, 0.8}, {0.5})), 9);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.would_change.find("larger eps_bar still to come (2120.74)"), std::string::npos) << v.would_change;
  EXPECT_EQ(judged(peaked({0.2, 0.5, 0.8}, {0.2, 0.5, 0.8}), 9).outcome, Outcome::not_reproduced);
  EXPECT_EQ(judged(larger(peaked({0.2, 0.5, 0.8}, {0.2, 0.5, 0.8})), 9).outcome, Outcome::not_resolved);
  EXPECT_EQ(judged(larger(peaked({0.14, 0.32, 0.5, 0.68, 0.86}, {0.5})), 9).outcome, Outcome::not_reproduced);
  // A seed still to come at the energy judged changes nothing of which end is judged.
  Evidence seed = peaked({0.2, 0.5, 0.8}, {0.5});
  seed.dense_pending.push_back(testing::average(run(25, 1060.37, 0.46, 5)));
  EXPECT_EQ(judged(seed, 9).outcome, Outcome::reproduced);
}

TEST(ClaimNine, NotReproducedWhenTheProfileWithoutAdhesionHasOnePeak) {
  const Verdict v = judged(peaked({0.5}, {0.5}), 9);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimNine, NotReproducedWithFiveSignificantPeaks) {
  const Verdict v = judged(peaked({0.14, 0.32, 0.5, 0.68, 0.86}, {0.5}), 9);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimNine, NotReproducedWhenStrongAdhesionKeepsThePeaks) {
  const Verdict v = judged(peaked({0.2, 0.5, 0.8}, {0.2, 0.5, 0.8}, 0.005, 60, 0.06), 9);
  EXPECT_EQ(v.outcome, Outcome::not_reproduced) << v.measured;
}

TEST(ClaimNine, NotResolvedWhenTheSeedsBlurThePeaks) {
  // Three peaks on average, but each seed lifts one and lowers another by 90 %: their
  // prominences are not significant over four seeds, and no more than three are shown.
  Evidence e = peaked({0.2, 0.5, 0.8}, {0.5}, 0.0);
  for (results::Average& a : e.dense_runs)
    if (a.case_.adhesion_energy == 0.0) {
      const int s = static_cast<int>(a.case_.seed);
      const double lift = 0.9 * jitter(s) * (s <= 2 ? 1 : -1);
      std::vector<double>& phi = a.concentration_profile.value;
      const std::vector<double>& y = a.concentration_profile.y;
      for (std::size_t j = 0; j < phi.size(); ++j) {
        const double yj = y[j];
        if (yj < 0.08 || yj > 0.92) continue;
        double v = 0;
        for (const auto& [p, sign] : {std::pair{0.2, 1.0}, std::pair{0.5, -1.0}, std::pair{0.8, 1.0}})
          v += 0.5 * (1 + sign * lift) * std::exp(-std::pow((yj - p) / 0.06, 2));
        phi[j] = v;
      }
    }
  const Verdict v = judged(e, 9);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
}

TEST(ClaimNine, ACentralPeakSplitByAnInsignificantDipCountsOnce) {
  // The central crowd of every seed is two close peaks, 0.08 W apart in odd seeds (one hump)
  // and 0.14 W in even ones (split): the mean dips at the centre line, not significantly over
  // the seeds, and the profile counts three peaks.
  Evidence e = peaked({0.2, 0.5, 0.8}, {0.5}, 0.002);
  for (results::Average& a : e.dense_runs)
    if (a.case_.adhesion_energy == 0.0) {
      const int s = static_cast<int>(a.case_.seed);
      const double half = s % 2 ? 0.04 : 0.07;
      a.concentration_profile = profile(60, {0.2, 0.5 - half, 0.5 + half, 0.8}, 0.06, 0.002, s);
    }
  const Verdict v = judged(e, 9);
  EXPECT_EQ(v.outcome, Outcome::reproduced) << v.measured;
  EXPECT_NE(v.measured.find("3 significant peaks (at y/W = 0.21, 0.54, 0.79"), std::string::npos) << v.measured;  // one central peak
}

TEST(ClaimNine, ThePeakCountDoesNotDependOnTheRows) {
  // The same channel at R0 = 8 (W = 60 rows) and R0 = 15 (112 rows): the smoothing is in W.
  const Verdict coarse = judged(peaked({0.2, 0.5, 0.8}, {0.5}, 0.002, 60), 9);
  const Verdict fine = judged(peaked({0.2, 0.5, 0.8}, {0.5}, 0.002, 112), 9);
  EXPECT_EQ(coarse.outcome, Outcome::reproduced) << coarse.measured;
  EXPECT_EQ(fine.outcome, Outcome::reproduced) << fine.measured;
}

// ---- The table.

TEST(ClaimsTable, TransientsGiveNoVerdictsAndTheTableSaysSo) {
  Sweep s = plain();
  s.strain = 11;  // one steady strain unit, as the smoke profile
  Evidence e = of_flux(s);
  e.dense_runs = dense(30, 0, 100, 11).dense_runs;
  const std::vector<Verdict> v = check_claims(e);
  for (const int k : {1, 2, 3, 4, 5, 6, 9, 10}) EXPECT_EQ(claim(v, k).outcome, Outcome::no_verdict) << k;
  for (const int k : {7, 8}) EXPECT_EQ(claim(v, k).outcome, Outcome::not_resolved) << k;  // no runs at all
  const std::string md = markdown(v, "smoke", {}, shipped());
  EXPECT_NE(md.find("**No verdicts** for claims 1, 2, 3, 4, 5, 6, 9, 10:"), std::string::npos) << md;
}

TEST(ClaimsTable, RowsCarryTheSeedsNumbersTheLevelAndWhatWouldChangeThem) {
  Evidence e = of_flux(lifted(0.39));
  e.bias = quick_bias();
  const std::string md = markdown(check_claims(e), "quick", e.bias, e.criteria);
  EXPECT_EQ(md.rfind("# The seed's claims at profile `quick`\n", 0), 0u);
  EXPECT_NE(md.find("| # | the seed says | we measure | criterion | verdict | what would change it |"), std::string::npos);
  EXPECT_NE(md.find("two-sided at 95 %"), std::string::npos);
  EXPECT_NE(md.find("Qc/Q0 -20 ... -7 %"), std::string::npos);
  EXPECT_NE(md.find("+30 % (results), +20 % (introduction)"), std::string::npos);
  EXPECT_EQ(markdown({}, "quick", {}, shipped(), "Claims on a wider ladder").rfind("# Claims on a wider ladder\n", 0), 0u);
}

// Claim 1 needs every group: while one is left out of the fit (its runs cut short of the phi
// range), data that show every other group's maximum read "not resolved" and name it.
TEST(ClaimOne, AGroupLeftOutOfTheFitKeepsItNotResolved) {
  Evidence e = of_flux(lifted(0.39));
  ASSERT_EQ(judged(e, 1).outcome, Outcome::reproduced);
  results::GroupCase cut = e.flux_fit.groups.front().key;
  cut.case_.capillary = 9, cut.case_.adhesion_energy = 158;
  e.flux_fit.incomplete = {{cut, "phi 0.1-0.3 of 0.1-0.46"}};
  const Verdict v = judged(e, 1);
  EXPECT_EQ(v.outcome, Outcome::not_resolved) << v.measured;
  EXPECT_NE(v.measured.find("1 groups left out, their phi range incomplete: Ca 9, lambda 1, eps_bar 158 (phi 0.1-0.3 of 0.1-0.46)"), std::string::npos) << v.measured;
  EXPECT_NE(v.would_change.find("complete the 1 groups"), std::string::npos) << v.would_change;
}

// A run whose membrane drifted past the shape targets is named beside each verdict resting on
// it; with none past them nothing is added.
TEST(ClaimsTable, RunsPastTheMembranesShapeTargetsAreNamed) {
  Evidence e = of_flux(lifted(0.39));
  for (const Verdict& v : check_claims(e)) EXPECT_EQ(v.measured.find("shape targets"), std::string::npos) << v.claim;
  e.flux_runs[0].quality.perimeter_drift = 0.017;
  e.flux_runs[1].quality.area_drift = 0.0016;
  e.flux_runs[2].quality.perimeter_drift = shipped().max_perimeter_drift;  // on the target: within it
  const std::vector<Verdict> v = check_claims(e);
  const std::string named = fmt::format("2 of {} runs past the membrane's shape targets (1 % in perimeter, 0.1 % in area; "
                                        "the largest 1.7 % and 0.16 %)",
                                        e.flux_runs.size());
  for (const int k : {1, 2, 3, 4, 5, 6}) EXPECT_NE(claim(v, k).measured.find(named), std::string::npos) << claim(v, k).measured;
  EXPECT_EQ(claim(v, 9).measured.find("shape targets"), std::string::npos);  // the dense runs held them
}

TEST(ClaimsTable, CriteriaAreWrittenFromTheConstantsTheyUse) {
  const std::vector<Verdict> v = check_claims(dense(30, 0));
  const std::string c10 = claim(v, 10).criterion;
  EXPECT_NE(c10.find(fmt::format("1/{:.0f}", 1 / shipped().reversible_fraction)), std::string::npos) << c10;
  EXPECT_NE(c10.find(fmt::format("at least {} strain units", shipped().min_steady_strain)), std::string::npos) << c10;
  const std::string c4 = judged(of_flux(lifted(0.39)), 4).criterion;
  EXPECT_NE(c4.find(fmt::format("within {:.0f} points", 100 * shipped().gain_tolerance)), std::string::npos) << c4;
}

// The criteria file: the shipped one holds the seed's numbers; a missing, unknown or
// out-of-range key is refused in one line naming the file and the key.
TEST(Criteria, TheShippedFileHoldsTheSeedsNumbersAndBadFilesAreRefused) {
  EXPECT_EQ(shipped().physiological_adhesion, 36.81);
  EXPECT_EQ(shipped().seed_irreversible, (std::vector<double>{147.27, 220.91}));
  EXPECT_EQ(shipped().profile_peaks, 3);
  std::ifstream in(std::string(RBC_SOURCE_DIR) + "/study/seed/claims.toml");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const auto refusal = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      parse_criteria(t, "c.toml");
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("min_steady_strain = 20.0", ""), "c.toml: lacks judge.min_steady_strain");
  EXPECT_EQ(refusal("min_steady_strain = 20.0", "min_steady_strain = 20.0\nminimum = 3"), "c.toml: unknown key judge.minimum");
  EXPECT_EQ(refusal("merge_tolerance = 0.05", "merge_tolerance = -0.05"), "c.toml: claim7.merge_tolerance must be a positive number");
  EXPECT_EQ(refusal("peaks = 3", "peaks = 2.5"), "c.toml: claim9.peaks must be a positive integer");
  EXPECT_EQ(refusal("fraction = 0.05", "fraction = 0.5"), "c.toml: reversibility.fraction must lie in [fraction_low, fraction_high]");
  EXPECT_EQ(refusal("[dense]", "[dense]\n[extra]"), "c.toml: unknown section [extra]");
  EXPECT_EQ(refusal("min_steady_strain = 20.0", "min_steady_strain = 20.0"), "accepted");
}

}  // namespace
}  // namespace rbc::claims
