// The cost tally: per study its runs, the finished ones and their cost; shared runs once in the
// profile's row; the table rbc-archive tally writes.
#include <gtest/gtest.h>

#include "study/cost.hpp"

namespace rbc::study {
namespace {

CaseCost done(const std::string& name, double cpu, double wall) {
  results::Cost c;
  c.cpu_seconds = cpu;
  c.wall_seconds = wall;
  c.lattice_updates = 1e6 * cpu;
  return {name, true, c, false};
}

TEST(CostTally, SumsTheFinishedRunsAndCountsTheRest) {
  const CostTally t = tally({done("a", 3600, 7200), {"b", false, std::nullopt, true}, done("c", 1800, 600), {"d", true, std::nullopt}});
  EXPECT_EQ(t.runs, 4u);
  EXPECT_EQ(t.finished, 3u);
  EXPECT_EQ(t.recorded, 2u);
  EXPECT_EQ(t.stopped, 1u);
  EXPECT_DOUBLE_EQ(t.cpu_seconds, 5400);
  EXPECT_DOUBLE_EQ(t.wall_seconds, 7800);
  EXPECT_EQ(t.longest_case, "a");
  EXPECT_DOUBLE_EQ(t.longest_wall_seconds, 7200);
}

TEST(CostTally, ARunListedTwiceCountsOnce) {
  const CostTally t = tally({done("a", 100, 100), done("a", 100, 100)});
  EXPECT_EQ(t.runs, 1u);
  EXPECT_DOUBLE_EQ(t.cpu_seconds, 100);
}

TEST(CostTable, ARowAStudyAndTheSharedRunsOnceInTheLast) {
  const std::string md = cost_table("paper", {{"flux", {done("a", 3600, 7200), {"b", false, std::nullopt}}},
                                              {"viscosity", {done("a", 3600, 7200), done("c", 7200, 7200)}}});
  EXPECT_EQ(md.rfind("# Cost of profile paper\n", 0), 0u) << md;
  EXPECT_NE(md.find("| flux | 2 | 1 | 0 | 1 | 2 | 120 (a) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| viscosity | 2 | 2 | 0 | 3 | 4 | 120 (a) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| every run once | 3 | 2 | 0 | 3 | 4 | 120 (a) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("1 million lattice updates per CPU second"), std::string::npos) << md;
}

TEST(CostTable, SaysWhenFinishedRunsDidNotRecordTheirCostAndWhichStopped) {
  const std::string md = cost_table("quick", {{"s", {{"a", true, std::nullopt}, {"b", false, std::nullopt, true}}}});
  EXPECT_NE(md.find("| s | 2 | 1 (0 recorded their cost) | 1 | 0 | 0 |  |\n"), std::string::npos) << md;
}

TEST(CostTable, RefusesAStudyWithoutRunsOrNamedTwice) {
  EXPECT_THROW(cost_table("p", {{"s", {}}}), std::invalid_argument);
  EXPECT_THROW(cost_table("p", {{"s", {done("a", 1, 1)}}, {"s", {done("b", 1, 1)}}}), std::invalid_argument);
}

}  // namespace
}  // namespace rbc::study
