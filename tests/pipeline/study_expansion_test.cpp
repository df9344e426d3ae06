// rbc-study as `make -j` runs it: several expansions at once into one runs directory.
#include <string>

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

}  // namespace
}  // namespace rbc::pipeline
