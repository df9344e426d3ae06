// avg.json as types (results/average_file.hpp): what is written reads back field for field;
// another schema version, a missing key or a value of the wrong kind is refused in one line
// naming the file and the key; files written before the case recorded the run length and the
// seed read with them.
#include <gtest/gtest.h>

#include <string>

#include "average_fixture.hpp"
#include "results/average_file.hpp"
#include "results/seed_ask_file.hpp"
#include "temp_files.hpp"

namespace rbc::results {
namespace {

using nlohmann::json;

std::string refusal(const json& j) {
  try {
    average_from_json(j, "runs/x/avg.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(AverageFile, WhatIsWrittenReadsBackFieldForField) {
  json j = testing::average_json({{"dynamics", {{"inclination", {{"mean", 0.1}, {"stderr", 0.01}}},
                                                {"angle_rate", -0.14}, {"membrane_rate", -0.5},
                                                {"lateral_position", {{"mean", 0.5}, {"stderr", 0.001}}}}},
                                  {"aggregation", {{"halves", {{"from_strain", {10.0, 30.0}},
                                                               {"mean_cluster_size", {2.0, 2.5}},
                                                               {"breakups_per_strain", {0.1, 0.0}}}}}},
                                  {"provenance", {{"results_version", 1}, {"simulated_by", "abc"},
                                                  {"averaged_by", "def"}, {"scene_digest", "0123"}}}});
  const Average a = average_from_json(j, "test");
  EXPECT_EQ(a.case_.kernel, "peskin4");
  EXPECT_EQ(a.case_.width, 60);
  ASSERT_TRUE(a.dynamics.has_value());
  EXPECT_DOUBLE_EQ(a.dynamics->angle_rate, -0.14);
  ASSERT_TRUE(a.aggregation.halves.has_value());
  EXPECT_DOUBLE_EQ(a.aggregation.halves->mean_cluster_size[1], 2.5);
  EXPECT_EQ(a.provenance.scene_digest, "0123");
  EXPECT_FALSE(a.suspension_flux.has_value());
  const json back = to_json(a);
  EXPECT_EQ(back["schema"], average_schema);
  j["schema"] = average_schema;
  j["velocity_profile"]["scale"] = "u_x / u_m";
  EXPECT_EQ(back, j);
  EXPECT_EQ(to_json(average_from_json(back, "again")), back);
}

TEST(AverageFile, ThisBuildsSchemaAndFilesWithoutTheKeyAreRead) {
  json j = testing::complete_average_json();
  EXPECT_NO_THROW(average_from_json(j, "no key: version 1"));
  j["schema"] = average_schema;
  EXPECT_NO_THROW(average_from_json(j, "this version"));
}

TEST(AverageFile, AnotherSchemaVersionIsRefusedInOneLine) {
  json j = testing::complete_average_json();
  j["schema"] = average_schema + 1;
  const std::string why = refusal(j);
  EXPECT_NE(why.find("runs/x/avg.json: avg.json of schema version 2"), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);
}

TEST(AverageFile, MissingKeysAndWrongKindsAreNamed) {
  json j = testing::complete_average_json();
  j["case"].erase("kernel");
  EXPECT_EQ(refusal(j), "runs/x/avg.json: avg.json lacks \"case.kernel\"");
  j = testing::complete_average_json();
  j["flux_ratio"]["mean"] = "high";
  EXPECT_EQ(refusal(j), "runs/x/avg.json: avg.json key \"flux_ratio.mean\" is not a number");
  j = testing::complete_average_json();
  j.erase("quality");
  EXPECT_EQ(refusal(j), "runs/x/avg.json: avg.json lacks \"quality\"");
  j = testing::complete_average_json();
  j["concentration_profile"]["phi"] = {0.1};
  EXPECT_NE(refusal(j).find("concentration_profile"), std::string::npos);
  EXPECT_NE(refusal(json::array()).find("not a JSON object"), std::string::npos);
}

// Files written before avg.json's case recorded the run length and the seed are read with them
// (the strain reached, seed 1), so that they group with newer files of the same point (the
// fits once split such points into groups of their own).
TEST(AverageFile, OlderFilesAreReadWithTheRunLengthAndSeedTheirCaseLacks) {
  json old = testing::complete_average_json();
  old["case"].erase("strain");
  old["case"].erase("seed");
  old["strain"] = 50.0;
  json newer = testing::complete_average_json();
  newer["case"]["strain"] = 40.0;  // recorded: kept, even where the run went on further
  newer["case"]["seed"] = 3;
  testing::TempFiles files;
  const auto read = read_averages({files.write("old.json", old.dump()), files.write("new.json", newer.dump())});
  EXPECT_DOUBLE_EQ(read[0].case_.strain, 50.0);
  EXPECT_EQ(read[0].case_.seed, 1);
  EXPECT_DOUBLE_EQ(read[1].case_.strain, 40.0);
  EXPECT_EQ(read[1].case_.seed, 3);
}

TEST(AverageFile, WritingNeverReplacesAFileUnlessAsked) {
  testing::TempFiles files;
  const std::string path = files.write("avg.json", "precious");
  const Average a = testing::average({});
  EXPECT_THROW(write_average(a, path, false), std::invalid_argument);
  write_average(a, path, true);
  EXPECT_EQ(to_json(read_average(path)), to_json(a));
}

TEST(AverageFile, NamedParametersAndEstimatesAreTheFields) {
  const Average a = testing::average({{"case", {{"capillary", 9.0}}}, {"hematocrit", 0.2}});
  EXPECT_DOUBLE_EQ(parameter(a, "capillary"), 9.0);
  EXPECT_DOUBLE_EQ(parameter(a, "hematocrit"), 0.2);
  EXPECT_THROW(parameter(a, "kernel"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(estimate_named(a, "flux_ratio")->mean, 0.2);
  EXPECT_THROW(estimate_named(a, "quality"), std::invalid_argument);
}

// The judge's seed asks: read back as written, matched to a run by its case and phi alone;
// a file that is not one is refused in one line naming the key.
TEST(SeedAskFile, RoundTripsAndMatchesARunOfItsPoint) {
  const Average run = testing::average({{"hematocrit", 0.195}});
  Case c = run.case_;
  c.seed = 0;
  const std::vector<SeedAsk> asks = {{c, 0.195, 6, 1}, {c, 0.4, 8, 7}};
  const std::vector<SeedAsk> back = seed_asks_from_json(to_json(asks), "asks.json");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].point, c);
  EXPECT_EQ(back[1].seeds, 8);
  EXPECT_EQ(back[1].claim, 7);
  EXPECT_TRUE(asks_of(back[0], run));
  EXPECT_FALSE(asks_of(back[1], run));  // another phi
  Average other = run;
  other.case_.reynolds = 2;
  EXPECT_FALSE(asks_of(back[0], other));  // another case
  other = run;
  other.case_.seed = 5;
  EXPECT_TRUE(asks_of(back[0], other));  // another seed of the point
  nlohmann::json j = to_json(asks);
  for (const auto& [bad, key] : std::vector<std::pair<nlohmann::json, std::string>>{
           {nlohmann::json::array(), "not a seed-ask file"},
           {{{"schema", 2}, {"asks", nlohmann::json::array()}}, "schema version 2"},
           {[&] { auto b = j; b["asks"][0]["seeds"] = 1; return b; }(), "asks.0.seeds"},
           {[&] { auto b = j; b["asks"][1].erase("hematocrit"); return b; }(), "asks.1.hematocrit"},
           {[&] { auto b = j; b["asks"][0]["case"].erase("seed"); return b; }(), "asks.0.case.seed"}}) {
    try {
      seed_asks_from_json(bad, "asks.json");
      ADD_FAILURE() << bad.dump();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("asks.json: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace rbc::results
