// The profile's stability bound (study/stability_bound.hpp): a case whose springs are stiffer
// than k_l / nu0 allows gets the largest two-digit Re that holds it, a softer case keeps its
// own, and the bound reaches every study the profile expands. Where adhesion outweighs the
// springs' force scale, a profile's adhesion_stiffness_ratio stiffens the profile's springs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "study/stability_bound.hpp"
#include "study/study.hpp"
#include "temp_files.hpp"

namespace rbc::study {
namespace {

units::Scene stiff_case(double reynolds) {
  units::Scene s;
  s.flow.capillary = 0.9;
  s.adhesion.energy = 220.91;  // force scale eps_bar / 40 = 6.1 Ca
  s.cells.hematocrit = 0.2;
  s.flow.reynolds = reynolds;
  return s;
}

// A study of Ca = 0.9 at the given adhesion energies (a TOML list), phi = 0.2; `base` and
// `sweep` add keys to its [base] and its sweep.
std::string ca09_study(const std::string& energies, const std::string& base = "", const std::string& sweep = "") {
  return "[study]\nname = \"fig\"\n[base.cells]\nhematocrit = 0.2\n" + base +
         "[[sweep]]\n\"flow.capillary\" = [0.9]\n\"adhesion.energy\" = " + energies + "\n" + sweep;
}

TEST(StabilityBound, SpringRatioGrowsAsReTimesNu0) {
  units::Scene a = stiff_case(1.0);
  const double r1 = spring_ratio(a);
  a.flow.reynolds = 2.0;
  EXPECT_NEAR(spring_ratio(a) / r1, 2.0, 1e-9);
  a.numerics.tau_out = 1.5;  // nu0 doubles from 1/6 to 1/3
  EXPECT_NEAR(spring_ratio(a) / r1, 4.0, 1e-9);
}

TEST(StabilityBound, AStiffCaseGetsTheLargestTwoDigitReThatHoldsTheBound) {
  const units::Scene s = stiff_case(1.0);
  const double bound = 0.5 * spring_ratio(s);  // Re 0.5 would sit on it
  const units::Scene capped = within_stability(s, {bound * 0.999});
  EXPECT_DOUBLE_EQ(capped.flow.reynolds, 0.49);
  EXPECT_LE(spring_ratio(capped), bound * 0.999);
  units::Scene up = capped;
  up.flow.reynolds = 0.50;
  EXPECT_GT(spring_ratio(up), bound * 0.999);  // the next two-digit Re breaks it
  EXPECT_DOUBLE_EQ(within_stability(s, {bound}).flow.reynolds, 0.5);
}

// The capped Re is the double nearest its two digits, so that it prints (and names its case) as
// them: 19 * 0.1 would give 1.9000000000000001.
TEST(StabilityBound, TheCappedReIsItsTwoDigitsExactly) {
  const units::Scene s = stiff_case(15.0);  // above every target, below the Mach limit
  const double per_re = spring_ratio(stiff_case(1.0));
  for (int exponent = -4; exponent <= -1; ++exponent)  // Re 0.001 ... 9.9
    for (int digits = 10; digits <= 99; ++digits) {
      const double target = std::stod(std::to_string(digits) + "e" + std::to_string(exponent));
      const units::Scene capped = within_stability(s, {(target + 0.5 * std::pow(10.0, exponent)) * per_re});
      EXPECT_EQ(capped.flow.reynolds, target) << digits << "e" << exponent;
    }
}

TEST(StabilityBound, ASofterCaseOrNoBoundKeepsItsRe) {
  const units::Scene s = stiff_case(0.4);
  EXPECT_DOUBLE_EQ(within_stability(s, {2 * spring_ratio(s)}).flow.reynolds, 0.4);
  EXPECT_DOUBLE_EQ(within_stability(s, {}).flow.reynolds, 0.4);
}

TEST(StabilityBound, TheProfilesBoundLowersEveryStudysStiffCasesAndNamesTheirRe) {
  rbc::testing::TempFiles f;
  const auto study = f.write("s.toml", ca09_study("[0.0, 220.91]"));
  // A bound of 0.326 times the stiff case's k_l / nu0 at Re = 1: above the soft case's (its force
  // scale is 1/0.9 against 220.91/40/0.9, a 5.52th), so only the stiff one is lowered, to 0.32.
  const double bound = 0.326 * spring_ratio(stiff_case(1.0));
  const auto profile = f.write("p.toml", "[flow]\nreynolds = 1.0\n[stability]\nmax_spring_ratio = " +
                                             std::to_string(bound) + "\n");
  const Study s = expand(study, profile);
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "ca0.9_lam1_eps0_phi0.2");  // soft: the profile's Re 1
  EXPECT_DOUBLE_EQ(s.cases[0].scene.flow.reynolds, 1.0);
  EXPECT_DOUBLE_EQ(s.cases[1].scene.flow.reynolds, 0.32);
  EXPECT_EQ(s.cases[1].name, "ca0.9_lam1_eps220.91_phi0.2_reynolds0.32");
  for (const char* bad : {"[stability]\nmax_spring_ratio = 0.0\n", "[stability]\nmax_spring = 2.9\n",
                          "stability = 3\n"})
    EXPECT_THROW(expand(study, f.write("bad.toml", bad)), std::invalid_argument) << bad;
}

units::Scene adhesive(double capillary, double eps_bar) {
  units::Scene s;
  s.flow.capillary = capillary;
  s.adhesion.energy = eps_bar;
  s.cells.hematocrit = 0.4;
  return s;
}

// max(1, Ca, eps_bar / 20) against the engine's max(1, Ca, eps_bar / 40), rounded up to two
// digits, applied to both springs; where eps_bar / 20 <= max(1, Ca) nothing changes.
TEST(AdhesionSprings, StiffenWhereEpsBarOver20ExceedsOneAndCa) {
  struct Row {
    double ca, eps;
    int tenths;  // the factor, in tenths: 100 x 1.1 must read 110, not 110.00000000000001
  };
  for (const Row& r : {Row{0.9, 36.81, 19},     // 1.8405
                       Row{0.9, 220.91, 20},    // 11.05 / 5.52
                       Row{9, 220.91, 13},      // 11.05 / 9
                       Row{25, 530.18, 11},     // 26.51 / 25
                       Row{25, 1060.37, 20},    // 53.0 / 26.5
                       Row{0.9, 15.1, 10},      // 0.755 < 1
                       Row{25, 220.91, 10},     // 11.05 < 25
                       Row{90, 1060.37, 10},    // 53.0 < 90
                       Row{0.9, 0.0, 10}}) {
    const units::Scene s = with_adhesion_springs(adhesive(r.ca, r.eps), 20);
    EXPECT_EQ(s.numerics.stretching, 100.0 * r.tenths / 10) << r.ca << " " << r.eps;
    EXPECT_EQ(s.numerics.area, 1e5 * r.tenths / 10) << r.ca << " " << r.eps;
    // The stiffened scale is never below the one asked for.
    EXPECT_GE(s.numerics.stretching / 100.0 * std::max({1.0, r.ca, r.eps / 40}), std::max({1.0, r.ca, r.eps / 20}) * (1 - 1e-12));
  }
  // No ratio: the engine's scale.
  EXPECT_EQ(with_adhesion_springs(adhesive(0.9, 220.91), 0).numerics.stretching, 100.0);
}

// Through a study: the stiffened case names its springs, and the spring-ratio bound halves its Re
// with k_l doubled; a soft case keeps the profile's springs and Re.
TEST(AdhesionSprings, TheProfilesRatioStiffensAStudysStrongAdhesionAndLowersItsRe) {
  rbc::testing::TempFiles f;
  const auto study = f.write("s.toml", ca09_study("[15.1, 220.91]"));
  const double bound = 0.326 * spring_ratio(stiff_case(1.0));
  const auto profile = [&](const std::string& extra) {
    return f.write("p.toml", "[flow]\nreynolds = 1.0\n[stability]\nmax_spring_ratio = " + std::to_string(bound) + "\n" + extra);
  };
  const Study soft = expand(study, profile(""));
  const Study stiff = expand(study, profile("adhesion_stiffness_ratio = 20.0\n"));
  ASSERT_EQ(stiff.cases.size(), 2u);
  EXPECT_EQ(stiff.cases[0].name, soft.cases[0].name);  // 15.1 / 20 < 1
  EXPECT_EQ(stiff.cases[0].scene_text, soft.cases[0].scene_text);
  EXPECT_EQ(soft.cases[1].name, "ca0.9_lam1_eps220.91_phi0.2_reynolds0.32");
  EXPECT_EQ(stiff.cases[1].name, "ca0.9_lam1_eps220.91_phi0.2_reynolds0.16_area200000_stretching200");
  EXPECT_LE(spring_ratio(stiff.cases[1].scene), bound);
  // A study that sets the springs, in its sweep or its base, even to the profile's own, keeps them.
  for (const char* springs : {"\"numerics.stretching\" = [100.0]\n", "\"numerics.area\" = [1e5]\n"}) {
    const auto own = f.write("own.toml", ca09_study("[220.91]", "", springs));
    EXPECT_EQ(expand(own, profile("adhesion_stiffness_ratio = 20.0\n")).cases[0].name, soft.cases[1].name) << springs;
  }
  const auto own_base = f.write("base.toml", ca09_study("[220.91]", "[base.numerics]\nstretching = 100.0\n"));
  EXPECT_EQ(expand(own_base, profile("adhesion_stiffness_ratio = 20.0\n")).cases[0].name, soft.cases[1].name);
  for (const char* bad : {"adhesion_stiffness_ratio = 0.0\n", "adhesion_stiffness_ratio = 40.0\n",
                          "adhesion_stiffness_ratio = \"20\"\n"})
    EXPECT_THROW(expand(study, profile(bad)), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace rbc::study
