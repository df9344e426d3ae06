// rbc-study as `make -j` runs it: several expansions at once into one runs directory.
#include <chrono>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../unit/average_fixture.hpp"
#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

// Studies share cases (viscosity- and velocity-hematocrit are both the runs of
// flux-hematocrit), and Make expands them in parallel. Every expansion must succeed and leave
// whole scene files, whatever the interleaving. Eight expansions of one study at once, over five
// fresh directories, make the writers meet on the same files: when they shared one partial file,
// one writer renamed it away under another, which failed ("cannot rename").
TEST_F(Pipeline, ConcurrentExpansionsOfSharedCasesAllSucceed) {
  const std::string profile = write("tiny.toml", "[numerics]\nradius_lattice = 3.0\n");
  const std::string study = "'" + source("study/flux-hematocrit.toml") + "'";
  const std::string expand = "'" RBC_BIN_DIR "/rbc-study' " + study + " --profile " + profile +
                             " --runs concurrent";
  write("race.sh",
        "for round in 1 2 3 4 5; do\n"
        "  rm -rf concurrent; pids=\n"
        "  for i in 1 2 3 4 5 6 7 8; do\n"
        "    " + expand + " --make concurrent/$i.mk > /dev/null 2>> failures.txt & pids=\"$pids $!\"\n"
        "  done\n"
        "  for p in $pids; do wait $p || echo \"round $round: exit $?\" >> failures.txt; done\n"
        "done\n");
  ASSERT_EQ(std::system(("cd '" + dir.string() + "' && : > failures.txt && bash race.sh").c_str()),
            0);
  EXPECT_EQ(read("failures.txt"), "");

  // The last round left what one expansion alone writes, and no partial file.
  ASSERT_EQ(run("rbc-study", study + " --profile " + profile + " --runs alone").status, 0);
  int scenes = 0;
  for (const auto& entry : fs::directory_iterator(dir / "alone")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(read("concurrent/" + name + "/scene.toml"), read("alone/" + name + "/scene.toml"))
        << name;
    ++scenes;
  }
  EXPECT_GT(scenes, 10);
  for (const auto& entry : fs::recursive_directory_iterator(dir / "concurrent"))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
}

// A scene that cannot be put in place (here a directory stands where scene.toml goes) stops
// the expansion with the reason, and leaves no partial file beside it.
TEST_F(Pipeline, FailedSceneWriteLeavesNoPartialFile) {
  const std::string profile = write("tiny.toml", "[numerics]\nradius_lattice = 3.0\n");
  const std::string study = "'" + source("study/single-cell.toml") + "'";
  ASSERT_EQ(run("rbc-study", study + " --profile " + profile + " --runs first").status, 0);
  const fs::path scene = fs::directory_iterator(dir / "first")->path() / "scene.toml";
  const std::string name = scene.parent_path().filename().string();
  fs::create_directories(dir / "blocked" / name / "scene.toml" / "occupied");
  const auto r = run("rbc-study", study + " --profile " + profile + " --runs blocked");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("scene.toml"), std::string::npos) << r.err;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "blocked"))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
}

// The top-up as a user runs it: expand, the runs finish (their avg.json, made up here), then
// `rbc-study --top-up` names the point whose seeds disagree and writes the seeds file, and the
// next expansion with that file adds the new seeds' cases. Through Make, `make top-up` runs it
// over every figure study.
TEST_F(Pipeline, TopUpAddsSeedsWhereFinishedSeedsDisagree) {
  const std::string profile =
      write("p.toml", "[numerics]\nradius_lattice = 3.0\n[replicas]\nseeds = 2\nmax_seeds = 5\ntarget_error = 0.05\n");
  const std::string study = write("s.toml", "[study]\nname = \"s\"\nreplicated = true\n[sweep]\n"
                                            "\"cells.hematocrit\" = [0.1, 0.2]\n");
  const std::string args = study + " --profile " + profile + " --runs runs --seeds runs/seeds.json";
  ASSERT_EQ(run("rbc-study", args).status, 0);
  const std::string point = "ca25_lam1_eps0_phi0.2";
  ASSERT_TRUE(fs::exists(dir / "runs" / (point + "_seed2") / "scene.toml"));
  const auto avg = [&](const std::string& c, double flux) {
    write("runs/" + c + "/avg.json", testing::average_json({{"flux_ratio", {{"mean", flux}, {"stderr", 0.001}}}}).dump());
  };
  avg(point, 0.2);
  avg(point + "_seed2", 0.3);
  avg("ca25_lam1_eps0_phi0.1", 0.2);  // the other point: one seed finished

  const auto topped = run("rbc-study", args + " --top-up");
  ASSERT_EQ(topped.status, 0) << topped.err;
  EXPECT_EQ(topped.out, point + ": 2 -> 5 seeds (Qc/Q0 pooled error 20.0 %)\n");
  EXPECT_FALSE(fs::exists(dir / "runs" / (point + "_seed3"))) << "a top-up writes no scenes";
  ASSERT_EQ(run("rbc-study", args).status, 0);
  for (const char* seed : {"_seed3", "_seed4", "_seed5"})
    EXPECT_TRUE(fs::exists(dir / "runs" / (point + seed) / "scene.toml")) << seed;
  EXPECT_FALSE(fs::exists(dir / "runs" / (point + "_seed6")));
  EXPECT_EQ(run("rbc-study", args + " --top-up").out, "");  // the new seeds have not run

  EXPECT_NE(run("rbc-study", study + " --profile " + profile + " --runs runs --top-up").status, 0);
  write("runs/seeds.json", "{\"seeds\": {\"" + point + "\": -1}}");
  const auto bad = run("rbc-study", args);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("seeds.json"), std::string::npos) << bad.err;

  // make top-up over the figure studies of the smoke profile, nothing run yet: no point added,
  // an empty seeds file.
  const std::string make = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C '" RBC_SOURCE_DIR
                           "' --no-print-directory PROFILE=smoke SKIP_BUILD=1 WORK='" + dir.string() +
                           "/work' BUILD='" RBC_BUILD_DIR "' top-up > '" + dir.string() + "/make.log' 2>&1";
  ASSERT_EQ(std::system(make.c_str()), 0) << read("make.log");
  EXPECT_EQ(read("work/runs/smoke/seeds.json"), "{\n  \"seeds\": {}\n}\n");
  // Of a table's asks it reads the newer, make validate's or make verdicts': an older broken
  // one is not read, a newer broken one is, and refused by name.
  fs::create_directories(dir / "work/figures/smoke/so-far");
  write("work/figures/smoke/validation.asks.json", "not json");
  write("work/figures/smoke/so-far/validation.asks.json", "{\"schema\": 1, \"asks\": []}");
  const auto age = [&](const char* f, int hours) {
    fs::last_write_time(dir / f, fs::file_time_type::clock::now() - std::chrono::hours(hours));
  };
  age("work/figures/smoke/validation.asks.json", 2);
  age("work/figures/smoke/so-far/validation.asks.json", 1);
  ASSERT_EQ(std::system(make.c_str()), 0) << read("make.log");
  age("work/figures/smoke/so-far/validation.asks.json", 3);
  EXPECT_NE(std::system(make.c_str()), 0);
  EXPECT_NE(read("make.log").find("figures/smoke/validation.asks.json"), std::string::npos) << read("make.log");
}

// Seeds the claims ask: rbc-validate --asks names the points of a maximum the seeds do not yet
// show (claim 1: two seeds a point scatter by 0.03 about a peak 0.09 above the nearer end), and
// rbc-study --top-up --asks grants them within max_seeds, as `make top-up` chains the two.
TEST_F(Pipeline, TheClaimsAskSeedsAndTheTopUpGrantsThem) {
  const std::string profile =
      write("p.toml", "[numerics]\nradius_lattice = 3.0\n[replicas]\nseeds = 2\nmax_seeds = 6\ntarget_error = 0.5\n");
  const std::string study = write("s.toml", "[study]\nname = \"s\"\nreplicated = true\n[sweep]\n"
                                            "\"cells.hematocrit\" = [0.1, 0.2, 0.3]\n");
  const std::string args = study + " --profile " + profile + " --runs runs --seeds runs/seeds.json";
  ASSERT_EQ(run("rbc-study", args).status, 0);
  std::string avgs;
  for (const auto& [phi, flux] : {std::pair{0.1, 0.15}, std::pair{0.2, 0.25}, std::pair{0.3, 0.16}})
    for (const int seed : {1, 2}) {
      const std::string c = fmt::format("ca25_lam1_eps0_phi{}{}", phi, seed == 1 ? "" : "_seed2");
      write("runs/" + c + "/avg.json",
            testing::average_json({{"case", {{"seed", seed}}}, {"hematocrit", phi},
                                   {"flux_ratio", {{"mean", flux + (seed == 1 ? 0.03 : -0.03)}, {"stderr", 0.001}}}}).dump());
      avgs += " runs/" + c + "/avg.json";
    }
  ASSERT_EQ(run("rbc-fit", "hematocrit" + avgs + " -o fit.json").status, 0);
  const auto judged = run("rbc-validate", "--criteria '" + source("study/seed/claims.toml") +
                                              "' --claims 1 --flux-fit fit.json --flux-runs" + avgs + " -o v.md --asks asks.json");
  ASSERT_EQ(judged.status, 0) << judged.err;
  EXPECT_NE(read("v.md").find("not resolved"), std::string::npos);
  EXPECT_NE(judged.out.find("more seeds asked of 3 points (asks.json, make top-up)"), std::string::npos) << judged.out;
  const auto asks = nlohmann::json::parse(read("asks.json"));
  ASSERT_EQ(asks["asks"].size(), 3u) << asks.dump();  // the ends and the inner point
  const int wanted = asks["asks"][0]["seeds"].get<int>();
  ASSERT_GT(wanted, 2);
  ASSERT_LE(wanted, 6);
  const auto topped = run("rbc-study", args + " --top-up --asks asks.json");
  ASSERT_EQ(topped.status, 0) << topped.err;
  for (const char* phi : {"0.1", "0.2", "0.3"})
    EXPECT_NE(topped.out.find(fmt::format("ca25_lam1_eps0_phi{}: 2 -> {} seeds (claim 1 asks them)", phi, wanted)), std::string::npos)
        << topped.out;
  EXPECT_EQ(nlohmann::json::parse(read("runs/seeds.json"))["seeds"]["ca25_lam1_eps0_phi0.2"], wanted);
  // Beyond max_seeds: said, not granted; and --asks only goes with --top-up.
  const std::string tight = write("tight.toml", "[numerics]\nradius_lattice = 3.0\n[replicas]\nseeds = 2\nmax_seeds = " +
                                                    std::to_string(wanted - 1) + "\ntarget_error = 0.5\n");
  fs::remove(dir / "runs/seeds.json");
  const auto refused = run("rbc-study", study + " --profile " + tight + " --runs runs --seeds runs/seeds.json --top-up --asks asks.json");
  ASSERT_EQ(refused.status, 0) << refused.err;
  EXPECT_NE(refused.out.find(fmt::format("claim 1 asks {} seeds, beyond max_seeds {}: not granted", wanted, wanted - 1)), std::string::npos)
      << refused.out;
  EXPECT_EQ(read("runs/seeds.json"), "{\n  \"seeds\": {}\n}\n");
  EXPECT_NE(run("rbc-study", args + " --asks asks.json").status, 0);
}

}  // namespace
}  // namespace rbc::pipeline
