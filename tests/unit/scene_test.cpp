// Scene files: every key checked, one-line reasons naming the key.
#include <gtest/gtest.h>

#include "units/scene.hpp"

namespace rbc::units {
namespace {

std::string reason(const std::string& text) {
  try {
    parse_scene(text, "test.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, DefaultsRoundTripThroughCanonicalText) {
  Scene s;
  s.flow.capillary = 0.9;
  s.cells.hematocrit = 0.46;
  s.adhesion.energy = 220.91;
  const std::string text = to_toml(s);
  EXPECT_EQ(to_toml(parse_scene(text, "x")), text);
}

TEST(Scene, UnknownKeysAndSectionsAreRefused) {
  EXPECT_NE(reason("[flow]\ncapilary = 3\n").find("unknown key flow.capilary"), std::string::npos);
  EXPECT_NE(reason("[fluid]\nx = 1\n").find("unknown section [fluid]"), std::string::npos);
}

TEST(Scene, BadValuesAreRefusedWithTheKey) {
  EXPECT_NE(reason("[flow]\ncapillary = -1.0\n").find("flow.capillary"), std::string::npos);
  EXPECT_NE(reason("[flow]\ncapillary = nan\n").find("finite"), std::string::npos);
  EXPECT_NE(reason("[flow]\ncapillary = \"big\"\n").find("must be a number"), std::string::npos);
  EXPECT_NE(reason("[numerics]\ntau_out = 0.5\n").find("tau_out"), std::string::npos);
  EXPECT_NE(reason("[cells]\nhematocrit = 0.2\ncount = 3\n").find("not both"), std::string::npos);
  EXPECT_NE(reason("[numerics]\ncollision = \"mrt\"\n").find("collision"), std::string::npos);
}

TEST(Scene, MalformedTomlNamesTheLine) {
  const std::string r = reason("[flow]\ncapillary = = 2\n");
  EXPECT_NE(r.find("test.toml:2"), std::string::npos) << r;
  EXPECT_EQ(r.find('\n'), std::string::npos) << "reason must be one line";
}

TEST(Scene, IntegersAreAcceptedForNumbers) {
  EXPECT_DOUBLE_EQ(parse_scene("[flow]\ncapillary = 9\n", "x").flow.capillary, 9.0);
}

}  // namespace
}  // namespace rbc::units
