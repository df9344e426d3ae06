// The speed-accuracy table on synthetic runs with known answers: the centre is found, each
// knob's series is compared with its finest value, errors combine, and profiles on different
// grids are compared by interpolation; replicas (other seeds at the centre) give the spread
// of single runs and stay out of the knobs' series.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fit/tradeoff.hpp"
#include "fit/tradeoff_table.hpp"
#include "average_fixture.hpp"
#include "results/tradeoff_file.hpp"
#include "plot/figure.hpp"

namespace rbc::fit {
namespace {

using nlohmann::json;

results::Average run(double radius, double reynolds, double flux, double cpu, double profile_scale = 1.0,
                     std::int64_t seed = 1, double viscosity = 2.0) {
  const auto width = static_cast<long>(7.5 * radius), length = 4 * width;
  json y = json::array(), phi = json::array();
  const int n = static_cast<int>(width);
  for (int j = 0; j < n; ++j) {
    const double s = (j + 0.5) / n;
    y.push_back(s);
    phi.push_back(profile_scale * 0.3 * (1.0 + 0.5 * s * (1 - s)));
  }
  return testing::average({{"case", {{"capillary", 25.0}, {"viscosity_contrast", 1.0}, {"adhesion_energy", 0.0},
                    {"radius_lattice", radius}, {"reynolds", reynolds}, {"width", width}, {"length", length},
                    {"kernel", "peskin4"}, {"collision", "trt"}, {"tau_out", 1.0}, {"seed", seed},
                    {"strain", 50.0}}},
          {"hematocrit", 0.3},
          {"strain", 50.0},
          {"flux_ratio", {{"mean", flux}, {"stderr", 0.001}}},
          {"normalized_viscosity", {{"mean", viscosity}, {"stderr", 0.01}}},
          {"concentration_profile", {{"y", y}, {"phi", phi}, {"stderr", std::vector<double>(y.size(), 0.0)}}},
          {"cost", {{"cpu_seconds", cpu}, {"wall_seconds", cpu}}}});
}

// The tradeoff as its fit file holds it (results/tradeoff_file.hpp), read back for the tables.
json as_file(const std::vector<results::Average>& runs) {
  const json j = results::to_json(tradeoff(runs));
  EXPECT_EQ(results::to_json(results::tradeoff_from_json(j, "round trip")), j);
  return j;
}

TEST(Tradeoff, EachKnobAgainstItsFinestValueAroundTheCentre) {
  // Centre R0 = 8, Re = 1; R0 series 5, 8, 15 and Re series 0.1, 1.
  const std::vector<results::Average> runs{run(5, 1, 0.19, 10), run(8, 1, 0.20, 100), run(15, 1, 0.21, 1000, 1.1),
                               run(8, 0.1, 0.205, 1000)};
  const json t = as_file(runs);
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
  EXPECT_NE(tradeoff_markdown(results::tradeoff_from_json(t, "test")).find("(finest)"), std::string::npos);
  // Stability columns come from a run's quality.
  std::vector<results::Average> with_quality = runs;
  with_quality[0].quality = {0.0123, 0.0456, 0.0789, 0.0, 20, true};
  EXPECT_NE(tradeoff_markdown(tradeoff(with_quality)).find("1.2e-02 / 4.6e-02, 0.079"), std::string::npos);

  std::vector<results::Average> uncosted = runs;
  uncosted[0].cost.reset();
  EXPECT_THROW(tradeoff(uncosted), std::invalid_argument);
  EXPECT_THROW(tradeoff({run(8, 1, 0.2, 1)}), std::invalid_argument);  // nothing varied
}

TEST(Tradeoff, ReplicasAtTheCentreGiveTheRunToRunSpreadAndStayOutOfTheSeries) {
  // Seeds 1-3 at the centre (Qc/Q0 0.20, 0.22, 0.24; [eta] 2, 2, 2.3) and an R0 series at seed 1.
  const std::vector<results::Average> runs{run(5, 1, 0.19, 10),           run(8, 1, 0.20, 100), run(15, 1, 0.21, 1000),
                               run(8, 1, 0.22, 100, 1, 2),    run(8, 1, 0.24, 100, 1, 3, 2.3),
                               run(15, 1, 0.30, 1000, 1, 2)};  // another seed's R0 = 15: no finest
  const json t = as_file(runs);
  ASSERT_EQ(t["groups"].size(), 1u);
  const json& r0 = t["groups"][0];
  ASSERT_EQ(r0["runs"].size(), 3u);  // seed 1 only
  EXPECT_NEAR(r0["runs"][0]["flux_ratio_change"]["mean"].get<double>(), 0.19 / 0.21 - 1, 1e-12);
  ASSERT_EQ(t["replicas"].size(), 2u);  // the centre, and R0 = 15 with seeds 1 and 2
  const json& rep = t["replicas"][0];
  EXPECT_TRUE(rep["knob"].is_null());
  EXPECT_EQ(rep["seeds"], 3u);
  EXPECT_NEAR(rep["flux_ratio"]["mean"].get<double>(), 0.22, 1e-12);
  EXPECT_NEAR(rep["flux_ratio"]["relative_sd"].get<double>(), 0.02 / 0.22, 1e-12);  // sd of 0.20, 0.22, 0.24
  EXPECT_NEAR(rep["flux_ratio"]["relative_stderr"].get<double>(), 0.001 / 0.22, 1e-12);
  EXPECT_NEAR(rep["normalized_viscosity"]["mean"].get<double>(), 2.1, 1e-12);
  EXPECT_NEAR(rep["normalized_viscosity"]["relative_sd"].get<double>(), std::sqrt(0.03) / 2.1, 1e-12);
  EXPECT_NE(tradeoff_markdown(results::tradeoff_from_json(t, "test")).find("run-to-run sd"), std::string::npos);
  const json& fine = t["replicas"][1];
  EXPECT_EQ(fine["knob"], "radius_lattice");
  EXPECT_EQ(fine["value"], 15.0);
  EXPECT_EQ(fine["seeds"], 2u);
  EXPECT_NEAR(fine["flux_ratio"]["mean"].get<double>(), 0.255, 1e-12);
  EXPECT_NEAR(fine["flux_ratio"]["relative_sd"].get<double>(), 0.09 / std::sqrt(2.0) / 0.255, 1e-12);
  EXPECT_NE(tradeoff_markdown(results::tradeoff_from_json(t, "test")).find("| 25, 1, 0, 0.30 | radius_lattice 15 | 2 |"), std::string::npos);
}

// The run length is a knob like the others (longer is finer).
TEST(Tradeoff, RunLengthIsAKnob) {
  std::vector<results::Average> runs{run(8, 1, 0.20, 100), run(8, 1, 0.22, 400), run(5, 1, 0.19, 10)};
  runs[1].strain = runs[1].case_.strain = 200.0;
  const json t = as_file(runs);
  ASSERT_EQ(t["groups"].size(), 2u);
  const json& length = t["groups"][0]["knob"] == "strain" ? t["groups"][0] : t["groups"][1];
  EXPECT_EQ(length["finest"], 200.0);
  EXPECT_NEAR(length["runs"][0]["flux_ratio_change"]["mean"].get<double>(), 0.20 / 0.22 - 1, 1e-12);
}

// The summary over cases and seeds: every seed whose own series reaches the knob's finest value
// gives one pair per coarser value; their mean, sd, the mean's standard error and one pair's
// error from the block averages.
TEST(Tradeoff, PairedChangesPoolEverySeedThatReachesTheFinestValue) {
  const std::vector<results::Average> runs{run(5, 1, 0.19, 10, 1, 1), run(8, 1, 0.20, 100, 1, 1), run(15, 1, 0.21, 1000, 1, 1),
                               run(5, 1, 0.20, 10, 1, 2), run(8, 1, 0.22, 100, 1, 2), run(15, 1, 0.25, 1000, 1, 2),
                               run(8, 1, 0.23, 100, 1, 3),                              // a replica only
                               run(5, 1, 0.50, 10, 1, 4), run(8, 1, 0.60, 100, 1, 4)};  // no R0 = 15: left out
  const json t = as_file(runs);
  ASSERT_EQ(t["paired"].size(), 2u);
  const json& coarse = t["paired"][0];
  EXPECT_EQ(coarse["knob"], "radius_lattice");
  EXPECT_EQ(coarse["value"], 5.0);
  EXPECT_EQ(coarse["finest"], 15.0);
  EXPECT_EQ(coarse["pairs"], 2u);
  EXPECT_EQ(coarse["cases"], 1u);
  const double a = 0.19 / 0.21 - 1, b = 0.20 / 0.25 - 1;
  const json& q = coarse["flux_ratio_change"];
  EXPECT_NEAR(q["mean"].get<double>(), (a + b) / 2, 1e-12);
  EXPECT_NEAR(q["sd"].get<double>(), std::abs(a - b) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q["stderr"].get<double>(), std::abs(a - b) / 2, 1e-12);
  const double ea = std::sqrt(2.0) * 0.001 / 0.21, eb = std::sqrt(2.0) * 0.001 / 0.25;
  EXPECT_NEAR(q["pair_stderr"].get<double>(), std::sqrt((ea * ea + eb * eb) / 2), 1e-12);
  EXPECT_NEAR(t["paired"][1]["flux_ratio_change"]["mean"].get<double>(), (0.20 / 0.21 + 0.22 / 0.25) / 2 - 1, 1e-12);
  EXPECT_NE(tradeoff_markdown(results::tradeoff_from_json(t, "test")).find("| radius_lattice | 5 vs 15 | 2 (1) | -14.76 ± 5.24 % | 7.41 % |"), std::string::npos);
  // One pair: a mean without an sd.
  const json single = as_file({run(5, 1, 0.19, 10), run(8, 1, 0.20, 100), run(15, 1, 0.21, 1000)});
  EXPECT_EQ(single["paired"][0]["pairs"], 1u);
  EXPECT_TRUE(single["paired"][0]["flux_ratio_change"]["sd"].is_null());
  EXPECT_NE(tradeoff_markdown(results::tradeoff_from_json(single, "test")).find("| 1 (1) | -9.52 % | n/a |"), std::string::npos);
}

// The figure's tables: one row per non-finest run (|change| in %, its label), the replicas'
// spread per case; anything but one tradeoff fit is refused.
TEST(Tradeoff, FigureTablesHoldEveryChangeAndTheReplicaSpread) {
  const std::vector<results::Average> runs{run(5, 1, 0.19, 10), run(8, 1, 0.20, 100), run(15, 1, 0.21, 1000),
                               run(8, 1, 0.22, 100, 1, 2), run(8, 1, 0.24, 100, 1, 3)};
  const auto dir = std::filesystem::temp_directory_path() / "rbc_tradeoff_figure";
  std::filesystem::create_directories(dir);
  const plot::FigureMaker make = plot::figure_maker("tradeoff");
  ASSERT_TRUE(make);
  plot::Inputs fit_in;
  fit_in.tradeoffs = {tradeoff(runs)};
  const auto vars = make(fit_in, dir.string());
  EXPECT_EQ(vars.at("cases"), "1");
  // The x range spans the plotted costs (R0 = 5's 0.2 to R0 = 8's 2 CPU s a strain unit), padded.
  EXPECT_NEAR(std::stod(vars.at("xmin")), 0.2 / 1.6, 1e-9);
  EXPECT_NEAR(std::stod(vars.at("xmax")), 2.0 * 1.6, 1e-9);
  // The title's centre is the fit's: every knob at its most frequent value.
  EXPECT_NE(vars.at("centre").find("R0 = 8"), std::string::npos) << vars.at("centre");
  EXPECT_NE(vars.at("centre").find("Re = 1"), std::string::npos) << vars.at("centre");
  std::ifstream table(dir / "tradeoff.dat"), replicas(dir / "tradeoff-replicas.dat");
  std::string line, rows;
  while (std::getline(table, line))
    if (!line.empty() && line[0] != '#') rows += line + "\n";
  std::istringstream first(rows);
  double cpu = 0, dq = 0;
  std::string rest;
  first >> cpu >> dq >> rest >> rest >> rest >> rest;
  EXPECT_DOUBLE_EQ(cpu, 10.0 / 50.0);                   // R0 = 5 ...
  EXPECT_NEAR(dq, 100 * (1 - 0.19 / 0.21), 1e-4);         // ... 9.5 % below R0 = 15
  EXPECT_EQ(rest, "R0=5");
  EXPECT_NE(rows.find("R0=8"), std::string::npos);
  EXPECT_EQ(rows.find("R0=15"), std::string::npos);  // the finest is the reference, not a point
  double flux_sd = 0;
  replicas >> flux_sd;
  EXPECT_NEAR(flux_sd, 100 * 0.02 / 0.22, 1e-4);
  plot::Inputs average_in;
  average_in.averages = {runs[0]};
  average_in.average_origins = {"avg.json"};
  EXPECT_THROW(make(average_in, dir.string()), std::invalid_argument);
  // A fit without a series (an edited file) is refused, not drawn from nothing.
  plot::Inputs empty_in;
  empty_in.tradeoffs = {results::Tradeoff{}};
  EXPECT_THROW(make(empty_in, dir.string()), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rbc::fit
