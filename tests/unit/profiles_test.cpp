// The shipped profiles against the shipped figure studies (and the studies beyond the seed's
// figures): every case `make figures` or a `make study-NAME` beyond them (adhesion-range,
// shear-thinning, reversibility, reversibility-long, ...) runs under smoke, quick or paper
// derives to lattice parameters (Mach, tau, cells: units::derive refuses the impossible), and
// its membrane springs stay within the stiffness that was measured stable
// at its resolution. The explicit coupling bounds k_l / nu0 (units/lattice_parameters.hpp):
// dense adhesive suspensions at R0 = 5 went unstable from 1.75 (docs/validation.md); at R0 = 6
// (smoke) 1.45 held and 2.9 did not (make study-reynolds PROFILE=smoke); at R0 = 8 and 15
// (paper) 2.9 held in dense adhesive suspensions (make study-reynolds; by hand at R0 = 15,
// docs/accuracy.md), at R0 = 12 6.6 (make study-profile-choice and by hand). A profile or study
// edit that raises Re past these fails here before hours of runs stop on a guard.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "study/profile_accuracy.hpp"
#include "study/study.hpp"
#include "units/lattice_parameters.hpp"

namespace rbc::study {
namespace {

namespace fs = std::filesystem;

/// Largest k_l / nu0 measured stable at a lattice radius, rounded up in the third digit (the
/// measurements above: 1.4545 at R0 = 6, Ca = 0.9, eps_bar = 220.91, Re = 0.4; twice that at
/// Re = 0.8 from R0 = 8; at R0 = 12, tau_out = 1.5 6.6 in every corner of make
/// study-profile-choice at Re = 5 and in that case at Re = 0.91; at R0 = 15 5.8 in that case at
/// tau_out = 1.5, Re = 0.8, and 5.9 in every corner of make study-profile-choice at Re = 5,
/// tau_out = 1.5).
double measured_stable_spring_ratio(double radius_lattice) {
  if (radius_lattice < 8) return 1.46;
  if (radius_lattice < 12) return 2.91;
  return radius_lattice < 15 ? 6.6 : 5.8;
}

/// The studies of `make figures` and of the studies beyond the seed: all but the
/// four measurements of numerical knobs (tradeoff, extremes, reynolds, profile-choice), which probe the limits
/// on purpose.
std::vector<fs::path> figure_studies() {
  const std::set<std::string> measurements{"tradeoff", "extremes", "reynolds", "profile-choice"};
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(fs::path(RBC_SOURCE_DIR) / "study"))
    if (entry.path().extension() == ".toml" && !measurements.contains(entry.path().stem().string()))
      out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

class ShippedProfile : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedProfile, EveryFigureCaseIsWithinTheMeasuredStableSpringStiffness) {
  const fs::path profile = fs::path(RBC_SOURCE_DIR) / "study" / "profiles" / (GetParam() + ".toml");
  const auto studies = figure_studies();
  ASSERT_GE(studies.size(), 15u);
  std::set<std::string> cases;  // a case shared by several studies (cases_of) counts once
  for (const fs::path& path : studies) {
    const Study study = expand(path.string(), profile.string());
    for (const Case& c : study.cases) {
      cases.insert(c.name);
      units::LatticeParameters p;
      ASSERT_NO_THROW(p = units::derive(c.scene)) << path.filename() << " " << c.name;
      const double ratio = p.stretching_constant / p.viscosity;
      EXPECT_LE(ratio, measured_stable_spring_ratio(c.scene.numerics.radius_lattice))
          << path.filename().string() << " " << c.name << ": Re " << c.scene.flow.reynolds << ", R0 "
          << c.scene.numerics.radius_lattice;
    }
  }
  EXPECT_GT(cases.size(), 200u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, ShippedProfile, ::testing::Values("smoke", "quick", "paper"));

// The judge's resolution bias: quick's and paper's measured ranges read as written (lo <= hi,
// every shipped profile readable), smoke's not measured.
TEST(Profiles, ResolutionBiasIsReadFromEveryProfile) {
  const fs::path dir = fs::path(RBC_SOURCE_DIR) / "study" / "profiles";
  const analysis::ResolutionBias quick = read_resolution_bias((dir / "quick.toml").string());
  EXPECT_DOUBLE_EQ(quick.flux_ratio.lo, -0.20);
  EXPECT_DOUBLE_EQ(quick.flux_ratio.width(), 0.13);
  EXPECT_TRUE(quick.viscosity.measured());
  EXPECT_TRUE(read_resolution_bias((dir / "paper.toml").string()).flux_ratio.measured());
  EXPECT_FALSE(read_resolution_bias((dir / "smoke.toml").string()).flux_ratio.measured());
}

TEST(Profiles, AMalformedAccuracySectionIsRefused) {
  const fs::path p = fs::temp_directory_path() / "rbc_accuracy_test.toml";
  const auto refused = [&](const char* text) {
    std::ofstream(p) << text;
    EXPECT_THROW(read_resolution_bias(p.string()), std::invalid_argument) << text;
  };
  refused("[accuracy]\nflux_bias = [0, 1]\n");
  refused("[accuracy]\nflux_ratio_bias = [0.1, -0.1]\n");
  refused("[accuracy]\nflux_ratio_bias = 0.1\n");
  fs::remove(p);
}

}  // namespace
}  // namespace rbc::study
