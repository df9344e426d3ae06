// Seed top-up: how many seeds a point needs for a target error, which points of a study get
// them (from their runs' avg.json), the bounds of the profile, and the seeds file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "average_fixture.hpp"
#include "results/seed_ask.hpp"
#include "study/study.hpp"
#include "study/top_up.hpp"
#include "temp_files.hpp"

namespace rbc::study {
namespace {

namespace fs = std::filesystem;

struct Files : rbc::testing::TempFiles {
  void avg(const std::string& c, double flux, double stderr_, double phi = 0.3) const {
    write("runs/" + c + "/avg.json",
          rbc::testing::average_json({{"flux_ratio", {{"mean", flux}, {"stderr", stderr_}}}, {"hematocrit", phi}}).dump());
  }
};

TEST(TopUp, SeedsNeededFollowTheInverseSquareRootOfTheirNumber) {
  EXPECT_EQ(seeds_needed(2, 0.10, 0.05, 20), 8);   // half the error: four times the seeds
  EXPECT_EQ(seeds_needed(2, 0.075, 0.05, 20), 5);  // 4.5, rounded up
  EXPECT_EQ(seeds_needed(3, 0.05, 0.05, 20), 3);   // on target
  EXPECT_EQ(seeds_needed(2, 0.04, 0.05, 20), 2);
  EXPECT_EQ(seeds_needed(2, 0.30, 0.05, 8), 8);    // the profile's bound
  EXPECT_EQ(seeds_needed(8, 0.30, 0.05, 8), 8);
  EXPECT_THROW(seeds_needed(0, 0.1, 0.05, 8), std::invalid_argument);
  EXPECT_THROW(seeds_needed(2, 0.1, 0.0, 8), std::invalid_argument);
  EXPECT_THROW(seeds_needed(2, NAN, 0.05, 8), std::invalid_argument);
}

TEST(TopUp, OnlyFinishedPointsWhoseSeedsDisagreeGetMore) {
  Files f;
  const auto study = f.write("s.toml", "[study]\nname = \"s\"\nreplicated = true\n[sweep]\n"
                                       "\"cells.hematocrit\" = [0.1, 0.2, 0.3]\n");
  const auto profile = f.write("p.toml", "[replicas]\nseeds = 2\nmax_seeds = 4\ntarget_error = 0.05\n");
  f.avg("ca25_lam1_eps0_phi0.1", 0.200, 0.001);  // seeds agree: pooled error 0.25 %
  f.avg("ca25_lam1_eps0_phi0.1_seed2", 0.201, 0.001);
  f.avg("ca25_lam1_eps0_phi0.2", 0.20, 0.001);  // sd 0.0707, error 0.05 of 0.25: 20 %
  f.avg("ca25_lam1_eps0_phi0.2_seed2", 0.30, 0.001);
  f.avg("ca25_lam1_eps0_phi0.3", 0.20, 0.001);  // its second seed has not finished
  ExtraSeeds extra;
  const auto added = top_up(expand(study, profile), f.dir / "runs", extra);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].point, "ca25_lam1_eps0_phi0.2");
  EXPECT_EQ(added[0].from, 2);
  EXPECT_EQ(added[0].to, 4);  // 32 wanted, the profile allows 4
  EXPECT_NEAR(added[0].relative_error, 0.05 / 0.25, 1e-12);
  EXPECT_EQ(extra, (ExtraSeeds{{"ca25_lam1_eps0_phi0.2", 4}}));

  // Expanded with the seeds file, that point runs seeds 1-4 (never more than max_seeds).
  const Study more = expand(study, profile, extra);
  ASSERT_EQ(more.cases.size(), 8u);
  EXPECT_EQ(more.cases[5].name, "ca25_lam1_eps0_phi0.2_seed4");
  EXPECT_EQ(more.cases[5].point, "ca25_lam1_eps0_phi0.2");
  EXPECT_EQ(expand(study, profile, {{"ca25_lam1_eps0_phi0.2", 50}}).cases.size(), 8u);
  const auto of = f.write("of.toml", "[study]\nname = \"of\"\ncases_of = \"s\"\nreplicated = true\n");
  EXPECT_EQ(expand(of, profile, extra).cases.size(), 8u);  // a study of its cases runs them too
  // Its new seeds unfinished, a second top-up adds nothing; finished and agreeing, neither.
  EXPECT_TRUE(top_up(more, f.dir / "runs", extra).empty());
  f.avg("ca25_lam1_eps0_phi0.2_seed3", 0.25, 0.001);
  f.avg("ca25_lam1_eps0_phi0.2_seed4", 0.25, 0.001);
  EXPECT_TRUE(top_up(more, f.dir / "runs", extra).empty());  // at max_seeds
  EXPECT_EQ(extra.at("ca25_lam1_eps0_phi0.2"), 4);

  // Without a top-up in the profile, or for a study that is not replicated: nothing.
  const auto fixed = f.write("fixed.toml", "[replicas]\nseeds = 2\n");
  EXPECT_TRUE(top_up(expand(study, fixed), f.dir / "runs", extra).empty());
  const auto plain = f.write("plain.toml", "[study]\nname = \"plain\"\n[sweep]\n\"cells.hematocrit\" = [0.2]\n");
  EXPECT_TRUE(top_up(expand(plain, profile), f.dir / "runs", extra).empty());
  EXPECT_EQ(expand(plain, profile, {{"ca25_lam1_eps0_phi0.2", 4}}).cases.size(), 1u);
}

// A claim's ask is granted at its point (its case and achieved phi) once the point's seeds
// have finished, within max_seeds; one beyond max_seeds is reported and not granted.
TEST(TopUp, GrantsTheClaimsAsksWithinMaxSeeds) {
  Files f;
  const auto study = f.write("s.toml", "[study]\nname = \"s\"\nreplicated = true\n[sweep]\n"
                                       "\"cells.hematocrit\" = [0.1, 0.2, 0.3]\n");
  const auto profile = f.write("p.toml", "[replicas]\nseeds = 2\nmax_seeds = 6\ntarget_error = 0.05\n");
  for (const char* seed : {"", "_seed2"}) {  // seeds that agree: no top-up of their own
    f.avg(std::string("ca25_lam1_eps0_phi0.1") + seed, 0.200, 0.001, 0.098);
    f.avg(std::string("ca25_lam1_eps0_phi0.2") + seed, 0.250, 0.001, 0.195);
  }
  f.avg("ca25_lam1_eps0_phi0.3", 0.30, 0.001, 0.293);  // its second seed has not finished
  results::Case c = rbc::testing::average({}).case_;
  c.seed = 0;
  results::Case other = c;
  other.capillary = 9;
  const std::vector<results::SeedAsk> asks = {{c, 0.098, 5, 1}, {c, 0.195, 9, 2}, {other, 0.098, 6, 3}, {c, 0.1, 6, 4},
                                              {c, 0.293, 6, 5}, {c, 0.195, 12, 6}, {c, 0.098, 3, 7}};
  ExtraSeeds extra;
  const auto added = top_up(expand(study, profile), f.dir / "runs", extra, asks);
  ASSERT_EQ(added.size(), 2u);
  EXPECT_EQ(added[0].point, "ca25_lam1_eps0_phi0.1");
  EXPECT_EQ(added[0].to, 5);
  EXPECT_EQ(added[0].claim, 1);
  EXPECT_TRUE(added[0].granted);
  EXPECT_EQ(added[1].point, "ca25_lam1_eps0_phi0.2");  // once, the largest ask beyond
  EXPECT_EQ(added[1].to, 12);
  EXPECT_EQ(added[1].claim, 6);
  EXPECT_FALSE(added[1].granted);
  EXPECT_EQ(extra, (ExtraSeeds{{"ca25_lam1_eps0_phi0.1", 5}}));
  // Its new seeds not yet run, asked again: nothing new.
  const auto again = top_up(expand(study, profile, extra), f.dir / "runs", extra, {asks[0]});
  EXPECT_TRUE(again.empty());
}

TEST(TopUp, ProfileBoundsAndSeedsFilesAreChecked) {
  Files f;
  const auto study = f.write("s.toml", "[study]\nname = \"s\"\nreplicated = true\n");
  for (const char* bad : {"[replicas]\nseeds = 4\nmax_seeds = 2\ntarget_error = 0.05\n",
                          "[replicas]\nseeds = 2\nmax_seeds = 4\n",
                          "[replicas]\nseeds = 2\nmax_seeds = 4\ntarget_error = 0.0\n",
                          "[replicas]\nseeds = 2\nmax_seeds = 4\ntarget_error = 1.5\n",
                          "[replicas]\nseeds = 2\nmax_seeds = 4.5\ntarget_error = 0.05\n"})
    EXPECT_THROW(expand(study, f.write("bad.toml", bad)), std::invalid_argument) << bad;
  const Study s = expand(study, f.write("ok.toml", "[replicas]\nseeds = 2\nmax_seeds = 6\ntarget_error = 0.05\n"));
  EXPECT_EQ(s.replicas.max_seeds, 6);
  EXPECT_DOUBLE_EQ(s.replicas.target_error, 0.05);

  const ExtraSeeds extra{{"a", 3}, {"b", 8}};
  EXPECT_EQ(parse_extra_seeds(extra_seeds_text(extra), "seeds.json"), extra);
  for (const char* bad : {"", "[]", "{\"seeds\": 3}", "{\"seeds\": {\"a\": 0}}", "{\"seeds\": {\"a\": 2.5}}"})
    EXPECT_THROW(parse_extra_seeds(bad, "seeds.json"), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace rbc::study
