// The profile choice (lib/fit/profile_choice.hpp): the reference is the finest numerics, each
// candidate's verdict comes out every way (meets, fails by accuracy, fails by stability, not
// resolved by missing runs or by errors), and costs are ratios over shared points.
#include <gtest/gtest.h>

#include "fit/profile_choice.hpp"
#include "fit/profile_choice_table.hpp"

namespace rbc::fit {
namespace {

Numerics numerics(double r0, double re, double tau, double stretching = 100.0) {
  return {r0, re, tau, stretching, 1e5, "trt", "peskin4", 4.0};
}

const PhysicalPoint centre{25.0, 1.0, 0.0, 0.3, 1};
const PhysicalPoint corner{0.9, 1.0, 0.0, 0.3, 1};
const PhysicalPoint stiff{0.9, 10.0, 220.91, 0.4, 1};

ChoiceRun run(const Numerics& n, const PhysicalPoint& p, double flux, double eta, double cpu_per_strain,
              double flux_err = 0.001, double eta_err = 0.01) {
  ChoiceRun r;
  r.name = "r" + std::to_string(n.radius_lattice) + "_" + std::to_string(n.reynolds) + "_" +
           std::to_string(p.capillary);
  r.point = p;
  r.numerics = n;
  r.flux_ratio = {flux, flux_err};
  r.viscosity = {eta, eta_err};
  r.strain = 30;
  r.cpu_seconds = 30 * cpu_per_strain;
  return r;
}

ChoiceRun failed(const Numerics& n, const PhysicalPoint& p, const std::string& why) {
  ChoiceRun r;
  r.name = "failed";
  r.point = p;
  r.numerics = n;
  r.failure = why;
  return r;
}

const CandidateResult& candidate(const ProfileChoice& c, const Numerics& n) {
  for (const CandidateResult& r : c.candidates)
    if (r.numerics == n) return r;
  throw std::runtime_error("no such candidate");
}

const PointComparison& at(const CandidateResult& r, const PhysicalPoint& p) {
  for (const PointComparison& c : r.points)
    if (c.point == p) return c;
  throw std::runtime_error("no such point");
}

std::vector<ChoiceRun> references() {
  return {run(numerics(20, 1, 1), centre, 0.30, 2.0, 40.0), run(numerics(20, 1, 1), corner, 0.25, 3.0, 40.0)};
}

TEST(ProfileChoice, ClassifiesAChangeAgainstItsToleranceAtZErrors) {
  EXPECT_EQ(classify({0.01, 0.005}, 0.03, 2), Within::within);    // 0.02 <= 0.03
  EXPECT_EQ(classify({-0.05, 0.005}, 0.03, 2), Within::outside);  // 0.04 > 0.03
  EXPECT_EQ(classify({0.025, 0.005}, 0.03, 2), Within::not_resolved);
  EXPECT_EQ(classify({0.035, 0.005}, 0.03, 2), Within::not_resolved);
}

TEST(ProfileChoice, TheReferenceIsTheFinestFinishedNumerics) {
  std::vector<ChoiceRun> runs = references();
  runs.push_back(run(numerics(15, 1, 1), centre, 0.30, 2.0, 13.0));
  runs.push_back(failed(numerics(30, 1, 1), centre, "blew up"));  // finer, but never finished
  EXPECT_EQ(finest_numerics(runs), numerics(20, 1, 1));
  runs.push_back(run(numerics(20, 0.5, 1), centre, 0.30, 2.0, 80.0));
  EXPECT_EQ(finest_numerics(runs), numerics(20, 0.5, 1));  // same R0: the smaller Re
  EXPECT_THROW(finest_numerics({failed(numerics(20, 1, 1), centre, "x")}), std::invalid_argument);
}

TEST(ProfileChoice, ACandidateWithinBothTolerancesEverywhereMeetsTheAccuracy) {
  std::vector<ChoiceRun> runs = references();
  const Numerics c = numerics(15, 5, 1.5);
  runs.push_back(run(c, centre, 0.303, 2.1, 2.0));   // +1 %, +5 %
  runs.push_back(run(c, corner, 0.2475, 2.85, 2.0));  // -1 %, -5 %
  const ProfileChoice choice = compare_candidates(runs, Tolerances{});
  EXPECT_EQ(choice.reference, numerics(20, 1, 1));
  ASSERT_EQ(choice.points.size(), 2u);
  const CandidateResult& r = candidate(choice, c);
  EXPECT_EQ(r.verdict, Verdict::meets) << r.why;
  EXPECT_NEAR(r.largest_flux_change, 0.01, 1e-12);
  EXPECT_NEAR(r.largest_viscosity_change, 0.05, 1e-12);
  EXPECT_NEAR(r.cost_vs_reference, 0.05, 1e-12);
  EXPECT_NEAR(r.cpu_per_strain, 2.0, 1e-12);
}

TEST(ProfileChoice, OneChangeOutsideItsToleranceFailsTheCandidate) {
  std::vector<ChoiceRun> runs = references();
  const Numerics c = numerics(12, 5, 1.5);
  runs.push_back(run(c, centre, 0.303, 2.1, 1.0));
  runs.push_back(run(c, corner, 0.225, 3.1, 1.0));  // -10 % in Qc/Q0
  const ProfileChoice choice = compare_candidates(runs, Tolerances{});
  const CandidateResult& r = candidate(choice, c);
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.why.find("outside"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("Ca 0.9"), std::string::npos) << r.why;
  EXPECT_EQ(at(r, corner).flux, Within::outside);
  EXPECT_EQ(at(r, corner).viscosity, Within::within);
}

TEST(ProfileChoice, AViscosityChangeOutsideItsToleranceFailsTheCandidateToo) {
  std::vector<ChoiceRun> runs = references();
  const Numerics c = numerics(12, 5, 1.5);
  runs.push_back(run(c, centre, 0.30, 2.5, 1.0));  // +25 % in [eta]
  runs.push_back(run(c, corner, 0.25, 3.0, 1.0));
  EXPECT_EQ(candidate(compare_candidates(runs, Tolerances{}), c).verdict, Verdict::fails);
}

TEST(ProfileChoice, AStoppedRunFailsTheCandidateWithItsReasonEvenWithoutAReferenceThere) {
  std::vector<ChoiceRun> runs = references();
  const Numerics c = numerics(15, 10, 2);
  runs.push_back(run(c, centre, 0.30, 2.0, 0.5));
  runs.push_back(run(c, corner, 0.25, 3.0, 0.5));
  runs.push_back(failed(c, stiff, "step 6 (strain 0.001): a node moved 0.7 lattice units"));
  const ProfileChoice choice = compare_candidates(runs, Tolerances{});
  const CandidateResult& r = candidate(choice, c);
  EXPECT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.why.find("a node moved"), std::string::npos) << r.why;
  ASSERT_EQ(r.points.size(), 3u);  // the two reference points, then the stability-only one
  EXPECT_FALSE(r.points[2].has_reference);
  EXPECT_NE(profile_choice_markdown(choice).find("stopped: step 6"), std::string::npos);
  EXPECT_EQ(r.compared, 2);
  // A candidate that never ran through has no largest change to show.
  runs.push_back(failed(numerics(12, 10, 2), centre, "step 3: a node moved"));
  const std::string md = profile_choice_markdown(compare_candidates(runs, Tolerances{}));
  EXPECT_NE(md.find("| R0 12, Re 10, τ_out 2, k_l 100, k_s 100000 | fails | — | — | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("| fails | 0.0 % (2 of 2) |"), std::string::npos) << md;
}

TEST(ProfileChoice, MissingPointsOrUnresolvedChangesLeaveTheVerdictOpen) {
  std::vector<ChoiceRun> runs = references();
  const Numerics missing = numerics(15, 5, 1.5), noisy = numerics(15, 2, 2);
  runs.push_back(run(missing, centre, 0.30, 2.0, 2.0));
  runs.push_back(run(noisy, centre, 0.30, 2.0, 4.0, 0.02));  // Qc/Q0 +- 6.7 %: not resolved
  runs.push_back(run(noisy, corner, 0.25, 3.0, 4.0));
  const ProfileChoice choice = compare_candidates(runs, Tolerances{});
  const CandidateResult& m = candidate(choice, missing);
  EXPECT_EQ(m.verdict, Verdict::not_resolved);
  EXPECT_NE(m.why.find("1 of the 2"), std::string::npos) << m.why;
  const CandidateResult& n = candidate(choice, noisy);
  EXPECT_EQ(n.verdict, Verdict::not_resolved);
  EXPECT_EQ(at(n, centre).flux, Within::not_resolved);
  // Cheapest first.
  EXPECT_EQ(choice.candidates.front().numerics, missing);
}

TEST(ProfileChoice, CostsAreStatedAgainstTheBaselineOverSharedPoints) {
  std::vector<ChoiceRun> runs = references();
  const Numerics quick = numerics(8, 2, 1), c = numerics(15, 5, 1.5);
  runs.push_back(run(quick, centre, 0.28, 2.6, 0.8));
  runs.push_back(run(quick, corner, 0.22, 4.2, 1.2));
  runs.push_back(run(c, centre, 0.30, 2.0, 1.6));
  runs.push_back(run(c, corner, 0.25, 3.0, 3.6));
  const ProfileChoice choice = compare_candidates(runs, Tolerances{}, quick);
  ASSERT_TRUE(choice.baseline);
  EXPECT_NEAR(candidate(choice, c).cost_vs_baseline, (2.0 + 3.0) / 2, 1e-12);
  EXPECT_NEAR(candidate(choice, quick).cost_vs_baseline, 1.0, 1e-12);
  EXPECT_FALSE(compare_candidates(runs, Tolerances{}, numerics(10, 1, 1)).baseline);  // not run
}

TEST(ProfileChoice, AReferenceRunThatFailedIsReportedAndItsPointDropped) {
  std::vector<ChoiceRun> runs = references();
  runs.push_back(failed(numerics(20, 1, 1), stiff, "area lost"));
  const ProfileChoice choice = compare_candidates(runs, Tolerances{});
  EXPECT_EQ(choice.points.size(), 2u);
  ASSERT_EQ(choice.reference_failures.size(), 1u);
  EXPECT_NE(profile_choice_markdown(choice).find("Reference run failed"), std::string::npos);
}

TEST(ProfileChoice, TwoRunsOfTheSameNumericsAtTheSamePointAreRefused) {
  std::vector<ChoiceRun> runs = references();
  runs.push_back(references().front());
  EXPECT_THROW(compare_candidates(runs, Tolerances{}), std::invalid_argument);
}

}  // namespace
}  // namespace rbc::fit
