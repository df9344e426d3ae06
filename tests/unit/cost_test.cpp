// The cost tally: per study its runs, the finished ones and their cost; shared runs once in the
// profile's row; the table rbc-archive tally writes.
#include <gtest/gtest.h>

#include "study/cost.hpp"

namespace rbc::study {
namespace {

CaseCost done(const std::string& name, double cpu, double wall, const std::string& point = "",
              const std::string& numerics = "") {
  results::Cost c;
  c.cpu_seconds = cpu;
  c.wall_seconds = wall;
  c.lattice_updates = 1e6 * cpu;
  return {name, true, c, false, point, numerics, "", 0, std::nullopt};
}

CaseCost to_run(const std::string& name, const std::string& point, const std::string& numerics = "") {
  return {name, false, std::nullopt, false, point, numerics, "", 0, std::nullopt};
}

TEST(CostTally, SumsTheFinishedRunsAndCountsTheRest) {
  const std::vector<CaseCost> cases{done("a", 3600, 7200), {"b", false, std::nullopt, true, "", "", "", 0, std::nullopt}, done("c", 1800, 600),
                                    {"d", true, std::nullopt, false, "", "", "", 0, std::nullopt}};
  const CostTally t = tally(cases, cases);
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
  const std::vector<CaseCost> twice{done("a", 100, 100), done("a", 100, 100)};
  const CostTally t = tally(twice, twice);
  EXPECT_EQ(t.runs, 1u);
  EXPECT_DOUBLE_EQ(t.cpu_seconds, 100);
}

// An unfinished run costs what its point's finished seeds cost on average (found among every
// study's runs), else the median of the runs with its numerics, else its study's median run;
// with no finished run it is counted as unknown.
TEST(CostTally, EstimatesAnUnfinishedRunFromItsPointsSeedsElseItsNumericsElseTheMedian) {
  const std::vector<CaseCost> known{done("p_s1", 100, 1, "p", "fast"), done("p_s2", 300, 1, "p", "fast"),
                                    done("q_s1", 1000, 1, "q", "slow"), done("r_s1", 10, 1, "r", "fast"),
                                    done("s_s1", 40, 1, "s", "fast")};
  const CostTally t = tally({to_run("p_s3", "p"), to_run("new", "n"), to_run("alike", "m", "slow"),
                             done("r_s1", 10, 1, "r"), done("q_s1", 1000, 1, "q")},
                            known);
  EXPECT_DOUBLE_EQ(t.cpu_seconds_to_go, 200 + 505 + 1000);  // p's mean; the median of 10 and 1000; q's numerics
  EXPECT_EQ(t.estimated_from_the_median, 1u);
  EXPECT_EQ(t.unestimated, 0u);
  const CostTally none = tally({to_run("x", "x")}, {});
  EXPECT_EQ(none.unestimated, 1u);
  EXPECT_DOUBLE_EQ(none.cpu_seconds_to_go, 0);
}

// A run at an Re no finished run has (its springs stiffened, its Re lowered with them) costs
// what the runs of its numerics at other Re cost, scaled as 1/Re: a strain unit takes steps as 1/Re.
TEST(CostTally, ScalesTheRunsAtAnotherReAsOneOverRe) {
  auto keyed = [](CaseCost c, double re) {
    c.numerics_at_re1 = "r15";
    c.reynolds = re;
    return c;
  };
  const std::vector<CaseCost> known{keyed(done("soft", 100, 1, "a", "r15 re2"), 2.0),
                                    keyed(done("stiff", 500, 1, "b", "r15 re0.32"), 0.32),
                                    keyed(done("mid", 200, 1, "c", "r15 re1"), 1.0)};
  // cpu x Re: 200, 160, 200; their median 200, over Re 0.16.
  const CostTally t = tally({keyed(to_run("stiffer", "d", "r15 re0.16"), 0.16)}, known);
  EXPECT_DOUBLE_EQ(t.cpu_seconds_to_go, 200 / 0.16);
  EXPECT_EQ(t.estimated_from_the_median, 0u);
}

TEST(RunKeys, TheNumericsAtRe1DropReAndTheSpringsAndKeepTheResolution) {
  units::Scene a;
  a.flow.reynolds = 0.32;
  units::Scene b = a;
  b.flow.reynolds = 0.16;
  b.numerics.stretching = 200;
  b.numerics.area = 2e5;
  EXPECT_NE(run_keys(a).numerics, run_keys(b).numerics);
  EXPECT_EQ(run_keys(a).numerics_at_re1, run_keys(b).numerics_at_re1);
  EXPECT_DOUBLE_EQ(run_keys(b).reynolds, 0.16);
  b.numerics.radius_lattice = 20;
  EXPECT_NE(run_keys(a).numerics_at_re1, run_keys(b).numerics_at_re1);
}

// A run that stopped on a guard would stop again if rerun as it is: it is counted, not estimated.
TEST(CostTally, LeavesARunStoppedOnAGuardOutOfWhatIsToRun) {
  const std::vector<CaseCost> known{done("p_s1", 100, 1, "p", "fast")};
  CaseCost stopped = to_run("p_s2", "p", "fast");
  stopped.stopped = true;
  const CostTally t = tally({stopped, to_run("p_s3", "p", "fast")}, known);
  EXPECT_EQ(t.stopped, 1u);
  EXPECT_DOUBLE_EQ(t.cpu_seconds_to_go, 100);
  const std::string md = cost_table("paper", {{"s", {done("p_s1", 100, 1, "p", "fast"), stopped}}});
  EXPECT_NE(md.find("| s | 2 | 1 | 1 | 0.0278 | 0.000278 | 0.0167 (p_s1) | 0 |\n"), std::string::npos) << md;
}

// A point's key drops only the seed; its numerics also drop the physics the studies sweep and
// keep what sets a run's steps.
TEST(RunKeys, APointIsTheSceneButTheSeedItsNumericsAlsoButTheSweptPhysics) {
  units::Scene a;
  a.cells.seed = 3;
  a.cells.hematocrit = 0.3;
  a.flow.capillary = 0.9;
  a.adhesion.energy = 220.91;
  units::Scene seed = a;
  seed.cells.seed = 7;
  EXPECT_EQ(run_keys(a).point, run_keys(seed).point);
  EXPECT_EQ(run_keys(a).numerics, run_keys(seed).numerics);
  units::Scene swept = a;
  swept.cells.hematocrit = 0.46;
  swept.cells.viscosity_contrast = 10;
  swept.flow.capillary = 90;
  swept.adhesion.energy = 0;
  EXPECT_NE(run_keys(a).point, run_keys(swept).point);
  EXPECT_EQ(run_keys(a).numerics, run_keys(swept).numerics);
  for (auto change : {+[](units::Scene& s) { s.numerics.radius_lattice = 15; }, +[](units::Scene& s) { s.flow.reynolds = 0.32; },
                      +[](units::Scene& s) { s.run.strain = 250; }}) {
    units::Scene other = a;
    change(other);
    EXPECT_NE(run_keys(a).numerics, run_keys(other).numerics);
  }
}

TEST(CostTable, ARowAStudyAndTheSharedRunsOnceInTheLast) {
  const std::string md = cost_table("paper", {{"flux", {done("a", 3600, 7200, "pa"), to_run("b", "pa")}},
                                              {"viscosity", {done("a", 3600, 7200), done("c", 7200, 7200)}}});
  EXPECT_EQ(md.rfind("# Cost of profile paper\n", 0), 0u) << md;
  EXPECT_NE(md.find("| flux | 2 | 1 | 0 | 1 | 2 | 120 (a) | 1 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| viscosity | 2 | 2 | 0 | 3 | 4 | 120 (a) | 0 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| every run once | 3 | 2 | 0 | 3 | 4 | 120 (a) | 1 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("1 million lattice updates per CPU second"), std::string::npos) << md;
}

// Every run once by panel: a run shared by two studies counts once, the panels sort by flow, Ca
// and lambda, and their rows add up to the row of every run once.
TEST(CostTable, EveryRunOnceByPanelAddsUpToTheTotal) {
  auto in = [](CaseCost c, double ca, double lambda, const char* flow = "channel") {
    c.panel = Panel{flow, ca, lambda};
    return c;
  };
  const std::string md =
      cost_table("paper", {{"flux", {in(done("a", 3600, 7200), 0.9, 1), in(done("b", 1800, 1800), 25, 1)}},
                           {"lambda10", {in(done("a", 3600, 7200), 0.9, 1), in(done("c", 7200, 3600), 25, 10)}},
                           {"cell", {in(done("d", 360, 360), 1, 10, "shear"), done("e", 36, 36)}}});
  const auto at = md.find("## Every run once, by panel");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string panels = md.substr(at);
  const auto row_at = [&](const std::string& row) { return panels.find(row); };
  EXPECT_NE(row_at("| Ca = 0.9, λ = 1 | 1 | 1 | 0 | 1 | 2 | 120 (a) | 0 |\n"), std::string::npos) << panels;
  EXPECT_NE(row_at("| Ca = 25, λ = 1 | 1 | 1 | 0 | 0.5 |"), std::string::npos) << panels;
  EXPECT_NE(row_at("| Ca = 25, λ = 10 | 1 | 1 | 0 | 2 |"), std::string::npos) << panels;
  EXPECT_NE(row_at("| Ca = 1, λ = 10 (shear) | 1 | 1 | 0 | 0.1 |"), std::string::npos) << panels;
  EXPECT_NE(row_at("| scene unknown | 1 | 1 | 0 | 0.01 |"), std::string::npos) << panels;
  EXPECT_LT(row_at("| Ca = 0.9, λ = 1 |"), row_at("| Ca = 25, λ = 1 |"));
  EXPECT_LT(row_at("| Ca = 25, λ = 1 |"), row_at("| Ca = 25, λ = 10 |"));
  EXPECT_NE(md.find("| every run once | 5 | 5 | 0 | 3.61 |"), std::string::npos) << md;  // 1 + 0.5 + 2 + 0.1 + 0.01
}

TEST(CostTable, SaysWhenFinishedRunsDidNotRecordTheirCostAndWhichStopped) {
  const std::string md = cost_table("quick", {{"s", {{"a", true, std::nullopt, false, "", "", "", 0, std::nullopt}, {"b", false, std::nullopt, true, "", "", "", 0, std::nullopt}}}});
  EXPECT_NE(md.find("| s | 2 | 1 (0 recorded their cost) | 1 | 0 | 0 |  | 0 |\n"), std::string::npos) << md;
}

TEST(CostTable, RefusesAStudyWithoutRunsOrNamedTwice) {
  EXPECT_THROW(cost_table("p", {{"s", {}}}), std::invalid_argument);
  EXPECT_THROW(cost_table("p", {{"s", {done("a", 1, 1)}}, {"s", {done("b", 1, 1)}}}), std::invalid_argument);
}

}  // namespace
}  // namespace rbc::study
