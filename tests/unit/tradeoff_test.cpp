// The speed-accuracy table on synthetic runs with known answers: the centre is found, each
// knob's series is compared with its finest value, errors combine, and profiles on different
// grids are compared by interpolation.
#include <gtest/gtest.h>

#include "fit/tradeoff.hpp"

namespace rbc::fit {
namespace {

using nlohmann::json;

json run(double radius, double reynolds, double flux, double cpu, double profile_scale = 1.0) {
  const double width = 7.5 * radius, length = 4 * width;
  json y = json::array(), phi = json::array();
  const int n = static_cast<int>(width);
  for (int j = 0; j < n; ++j) {
    const double s = (j + 0.5) / n;
    y.push_back(s);
    phi.push_back(profile_scale * 0.3 * (1.0 + 0.5 * s * (1 - s)));
  }
  return {{"case", {{"capillary", 25.0}, {"viscosity_contrast", 1.0}, {"adhesion_energy", 0.0},
                    {"radius_lattice", radius}, {"reynolds", reynolds}, {"width", width}, {"length", length},
                    {"kernel", "peskin4"}, {"collision", "trt"}, {"tau_out", 1.0}}},
          {"hematocrit", 0.3},
          {"strain", 50.0},
          {"flux_ratio", {{"mean", flux}, {"stderr", 0.001}}},
          {"normalized_viscosity", {{"mean", 2.0}, {"stderr", 0.01}}},
          {"concentration_profile", {{"y", y}, {"phi", phi}}},
          {"cost", {{"cpu_seconds", cpu}, {"wall_seconds", cpu}}}};
}

TEST(Tradeoff, EachKnobAgainstItsFinestValueAroundTheCentre) {
  // Centre R0 = 8, Re = 1; R0 series 5, 8, 15 and Re series 0.1, 1.
  const std::vector<json> runs{run(5, 1, 0.19, 10), run(8, 1, 0.20, 100), run(15, 1, 0.21, 1000, 1.1),
                               run(8, 0.1, 0.205, 1000)};
  const json t = tradeoff(runs);
  ASSERT_EQ(t["groups"].size(), 2u);
  const json& r0 = t["groups"][0]["knob"] == "radius_lattice" ? t["groups"][0] : t["groups"][1];
  const json& re = t["groups"][0]["knob"] == "reynolds" ? t["groups"][0] : t["groups"][1];
  EXPECT_EQ(r0["finest"], 15.0);
  EXPECT_EQ(re["finest"], 0.1);
  EXPECT_EQ(r0["centre"]["radius_lattice"], 8.0);
  ASSERT_EQ(r0["runs"].size(), 3u);
  const json& coarse = r0["runs"][0];  // R0 = 5, coarsest first
  EXPECT_EQ(coarse["value"], 5.0);
  EXPECT_NEAR(coarse["flux_ratio_change"]["mean"].get<double>(), 0.19 / 0.21 - 1, 1e-12);
  EXPECT_NEAR(coarse["flux_ratio_change"]["stderr"].get<double>(), std::sqrt(2.0) * 0.001 / 0.21, 1e-12);
  EXPECT_NEAR(coarse["cpu_seconds_per_strain"].get<double>(), 10.0 / 50.0, 1e-12);
  // The finest profile is 1.1x the others: a 1/1.1 - 1 = -9.1 % relative difference everywhere.
  EXPECT_NEAR(coarse["concentration_difference"].get<double>(), 1 - 1 / 1.1, 1e-3);
  EXPECT_NEAR(re["runs"][0]["flux_ratio_change"]["mean"].get<double>(), 0.20 / 0.205 - 1, 1e-12);
  EXPECT_NE(tradeoff_markdown(t).find("(finest)"), std::string::npos);

  std::vector<json> uncosted = runs;
  uncosted[0]["cost"] = nullptr;
  EXPECT_THROW(tradeoff(uncosted), std::invalid_argument);
  EXPECT_THROW(tradeoff({run(8, 1, 0.2, 1)}), std::invalid_argument);  // nothing varied
}

}  // namespace
}  // namespace rbc::fit
