// Bad input: a one-line reason, a non-zero exit, before any work, and nothing overwritten.
#include <H5Cpp.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/archive.hpp"
#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

void expect_one_line_refusal(const Result& r, const std::string& mention) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
}

TEST_F(Pipeline, StagesRefuseBadInput) {
  write("unknown.toml", "[flow]\ncapilary = 25.0\n");
  expect_one_line_refusal(run("rbc-init", "unknown.toml -o a.h5"), "unknown key flow.capilary");
  write("mach.toml", "[flow]\nreynolds = 500.0\n");
  expect_one_line_refusal(run("rbc-init", "mach.toml -o a.h5"), "Mach");
  write("nan.toml", "[flow]\ncapillary = nan\n");
  expect_one_line_refusal(run("rbc-init", "nan.toml -o a.h5"), "finite");
  expect_one_line_refusal(run("rbc-init", "missing.toml -o a.h5"), "missing.toml");
  write("text.h5", "this is not HDF5");
  expect_one_line_refusal(run("rbc-simulate", "text.h5 -o raw.h5"), "not an HDF5 file");
  expect_one_line_refusal(run("rbc-average", "text.h5 -o avg.json"), "not an HDF5 file");
  expect_one_line_refusal(run("rbc-plot", "nosuchfigure text.h5 -o f.pdf --script x"),
                          "unknown figure");
  EXPECT_FALSE(fs::exists(dir / "a.h5"));
  EXPECT_FALSE(fs::exists(dir / "raw.h5"));
}

TEST_F(Pipeline, ExistingOutputsAreNotOverwritten) {
  write("ok.toml", "[run]\nstrain = 0.05\noutput_every = 0.005\n[numerics]\nradius_lattice = 2.0\n");
  ASSERT_EQ(run("rbc-init", "ok.toml -o init.h5").status, 0);
  write("raw.h5", "precious");
  expect_one_line_refusal(run("rbc-simulate", "init.h5 -o raw.h5"), "exists");
  EXPECT_EQ(read("raw.h5"), "precious");
  // A raw file given where an init file is expected is refused as foreign.
  ASSERT_EQ(run("rbc-simulate", "init.h5 -o good.h5 --quiet").status, 0);
  expect_one_line_refusal(run("rbc-simulate", "good.h5 -o other.h5"), "not an rbc2d");
  write("bad.json", "{\"case\": {}}");
  expect_one_line_refusal(run("rbc-plot", "poiseuille bad.json -o f.pdf --script '" +
                                              source("figures/poiseuille.gp") + "'"),
                          "lacks");
}

TEST_F(Pipeline, RbcFitFitsTheTableAndRefusesWrongInputs) {
  ASSERT_EQ(run("rbc-fit", "table1 '" + source("study/seed/table1.toml") + "' -o table1.json").status, 0);
  const auto fit = nlohmann::json::parse(read("table1.json"));
  EXPECT_EQ(fit["rows"].size(), 4u);
  EXPECT_TRUE(fit.contains("provenance"));
  expect_one_line_refusal(run("rbc-fit", "table1 '" + source("study/seed/table1.toml") + "' -o table1.json"),
                          "exists");
  write("bad.json", "{\"case\": {}}");
  expect_one_line_refusal(run("rbc-fit", "hematocrit bad.json -o h.json"), "lacks");
  write("avg.json", "{}");
  expect_one_line_refusal(run("rbc-fit", "adhesion avg.json -o a.json"), "optimal_hematocrit");
  expect_one_line_refusal(run("rbc-fit", "optimum avg.json -o a.json"), "kind");
  EXPECT_FALSE(fs::exists(dir / "h.json"));
  EXPECT_FALSE(fs::exists(dir / "a.json"));
}

// make verdicts hands rbc-fit the scenes of runs still to finish: such a scene is keyed as the
// average its run gives (case, achieved phi), so a further seed of a point of two finished
// seeds leaves the group standing; the second seed of a point of one, or a hematocrit no run
// has finished, leaves it out, named.
TEST_F(Pipeline, RbcFitTellsARunStillToComeFromAFinishedOne) {
  const std::string scene = "[run]\nstrain = 0.5\noutput_every = 0.01\nsnapshot_every = 0.1\n[numerics]\nradius_lattice = 4.0\n";
  for (const char* seed : {"1", "2"}) {
    const std::string s = seed;
    write("s" + s + ".toml", "[cells]\nhematocrit = 0.1\nseed = " + s + "\n" + scene);
    ASSERT_EQ(run("rbc-init", "s" + s + ".toml -o init" + s + ".h5").status, 0);
    ASSERT_EQ(run("rbc-simulate", "init" + s + ".h5 -o raw" + s + ".h5 --quiet").status, 0);
    ASSERT_EQ(run("rbc-average", "raw" + s + ".h5 -o avg" + s + ".json").status, 0);
  }
  write("seed3.toml", "[cells]\nhematocrit = 0.1\nseed = 3\n" + scene);
  write("denser.toml", "[cells]\nhematocrit = 0.2\n" + scene);
  ASSERT_EQ(run("rbc-fit", "hematocrit avg1.json avg2.json seed3.toml -o same.json").status, 0);
  EXPECT_FALSE(nlohmann::json::parse(read("same.json")).contains("incomplete")) << read("same.json");
  ASSERT_EQ(run("rbc-fit", "hematocrit avg1.json s2.toml -o one.json").status, 0);
  const nlohmann::json one = nlohmann::json::parse(read("one.json"));
  ASSERT_TRUE(one.contains("incomplete")) << read("one.json");
  EXPECT_EQ(one["incomplete"][0]["why"].get<std::string>().rfind("one seed so far at phi 0.", 0), 0u) << one["incomplete"];
  ASSERT_EQ(run("rbc-fit", "hematocrit avg1.json avg2.json denser.toml -o cut.json").status, 0);
  const nlohmann::json cut = nlohmann::json::parse(read("cut.json"));
  ASSERT_TRUE(cut.contains("incomplete")) << read("cut.json");
  EXPECT_EQ(cut["incomplete"][0]["why"].get<std::string>().rfind("pending at phi 0.", 0), 0u) << cut["incomplete"];
  EXPECT_TRUE(cut["groups"].empty());
}

// Every stage against every kind of bad input (issue 8): malformed TOML, unknown keys,
// out-of-range and NaN values, truncated and foreign HDF5 files, JSON that is broken or lacks
// fields. Each gets a one-line reason and a non-zero exit, is not killed by a signal (nor,
// in the sanitizer build, reported by a sanitizer: its report is more than one line), and
// leaves an existing output it was told to overwrite as it was.
TEST_F(Pipeline, EveryStageRefusesEveryKindOfBadInput) {
  // Good inputs to spoil.
  write("ok.toml", "[cells]\nhematocrit = 0.1\n[run]\nstrain = 0.5\noutput_every = 0.01\n"
                   "snapshot_every = 0.1\n[numerics]\nradius_lattice = 4.0\n");
  ASSERT_EQ(run("rbc-init", "ok.toml -o init.h5").status, 0);
  ASSERT_EQ(run("rbc-simulate", "init.h5 -o raw.h5 --quiet").status, 0);
  ASSERT_EQ(run("rbc-average", "raw.h5 -o avg.json").status, 0);
  const auto truncate = [&](const std::string& from, const std::string& to) {
    const std::string bytes = read(from);
    write(to, bytes.substr(0, bytes.size() / 2));
  };
  truncate("raw.h5", "truncated_raw.h5");
  truncate("init.h5", "truncated_init.h5");
  {  // HDF5, but not ours
    H5::H5File foreign((dir / "foreign.h5").string(), H5F_ACC_TRUNC);
    const hsize_t n = 3;
    foreign.createDataSet("data", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &n));
  }
  write("malformed.toml", "[flow\ncapillary = = 2\n");
  write("unknown.toml", "[cells]\nhematokrit = 0.2\n");
  write("range.toml", "[cells]\nhematocrit = 0.9\n");
  write("negative.toml", "[flow]\ncapillary = -1.0\n");
  write("nan.toml", "[cells]\nhematocrit = nan\n");
  write("inf.toml", "[adhesion]\nenergy = inf\n");
  write("study_unknown.toml", "[study]\nname = \"x\"\ndescription = \"x\"\ncolour = \"y\"\n"
                              "[sweep]\n\"cells.hematocrit\" = [0.1]\n");
  write("study_nan.toml", "[study]\nname = \"x\"\ndescription = \"x\"\n"
                          "[sweep]\n\"cells.hematocrit\" = [nan]\n");
  write("broken.json", "{\"case\": {\"hematocrit\": 0.1,");
  fs::create_directories(dir / "tally" / "c");
  write("tally/c/avg.json", "{\"case\": {\"hematocrit\": 0.1,");  // a damaged average in a study's tally
  nlohmann::json lacking = nlohmann::json::parse(read("avg.json"));
  lacking.erase("flux_ratio");
  write("lacking.json", lacking.dump());
  write("empty.json", "{}");
  write("table_one.json", "{\"fit\": \"table_one\"}");  // a fit no figure takes
  write("profile.toml", "[numerics]\nradius_lattice = 6.0\n");

  struct Case {
    std::string stage, args, output;  ///< output: an existing file the stage is told to replace
  };
  const std::vector<Case> cases{
      {"rbc-init", "malformed.toml -o out.h5", "out.h5"},
      {"rbc-init", "unknown.toml -o out.h5", "out.h5"},
      {"rbc-init", "range.toml -o out.h5", "out.h5"},
      {"rbc-init", "negative.toml -o out.h5", "out.h5"},
      {"rbc-init", "nan.toml -o out.h5", "out.h5"},
      {"rbc-init", "inf.toml -o out.h5", "out.h5"},
      {"rbc-init", "raw.h5 -o out.h5", "out.h5"},
      {"rbc-study", "malformed.toml --profile profile.toml --runs runs", ""},
      {"rbc-study", "study_unknown.toml --profile profile.toml --runs runs", ""},
      {"rbc-study", "study_nan.toml --profile profile.toml --runs runs", ""},
      {"rbc-study", "study_nan.toml --profile malformed.toml --runs runs", ""},
      {"rbc-study", "study_nan.toml --profile unknown.toml --runs runs", ""},
      {"rbc-simulate", "truncated_init.h5 -o out.h5", "out.h5"},
      {"rbc-simulate", "foreign.h5 -o out.h5", "out.h5"},
      {"rbc-simulate", "raw.h5 -o out.h5", "out.h5"},
      {"rbc-simulate", "malformed.toml -o out.h5", "out.h5"},
      {"rbc-simulate", "init.h5 -o out.h5 --strain nan", "out.h5"},
      {"rbc-simulate", "init.h5 -o out.h5 --strain -1", "out.h5"},
      {"rbc-simulate", "init.h5 -o out.h5 --target-error 2", "out.h5"},
      {"rbc-simulate", "init.h5 -o out.h5 --checkpoint-every nan", "out.h5"},
      {"rbc-average", "truncated_raw.h5 -o out.json", "out.json"},
      {"rbc-average", "foreign.h5 -o out.json", "out.json"},
      {"rbc-average", "init.h5 -o out.json", "out.json"},
      {"rbc-average", "raw.h5 -o out.json --steady-from nan", "out.json"},
      {"rbc-average", "raw.h5 -o out.json --steady-from 1e9", "out.json"},
      {"rbc-fit", "hematocrit broken.json -o out.json", "out.json"},
      {"rbc-fit", "hematocrit lacking.json -o out.json", "out.json"},
      {"rbc-fit", "viscosity empty.json -o out.json", "out.json"},
      {"rbc-fit", "adhesion broken.json -o out.json", "out.json"},
      {"rbc-fit", "hematocrit avg.json malformed.toml -o out.json", "out.json"},
      {"rbc-fit", "viscosity avg.json negative.toml -o out.json", "out.json"},
      {"rbc-fit", "tradeoff avg.json ok.toml -o out.json", "out.json"},
      {"rbc-fit", "table1 malformed.toml -o out.json", "out.json"},
      {"rbc-fit", "table1 unknown.toml -o out.json", "out.json"},
      {"rbc-fit", "tradeoff lacking.json -o out.json", "out.json"},
      {"rbc-plot", "poiseuille broken.json -o out.pdf", "out.pdf"},
      {"rbc-plot", "poiseuille lacking.json -o out.pdf", "out.pdf"},
      {"rbc-plot", "flux-hematocrit lacking.json -o out.pdf", "out.pdf"},
      {"rbc-plot", "poiseuille table_one.json -o out.pdf", "out.pdf"},
      {"rbc-plot", "snapshots-lambda1 truncated_raw.h5 -o out.pdf", "out.pdf"},
      {"rbc-plot", "single-cell foreign.h5 -o out.pdf", "out.pdf"},
      {"rbc-validate", "--flux-fit broken.json -o out.md", "out.md"},
      {"rbc-validate", "--flux-fit lacking.json -o out.md", "out.md"},
      {"rbc-validate", "--flux-runs lacking.json -o out.md", "out.md"},
      {"rbc-validate", "-o out.md --asks nodir/asks.json", "out.md"},  // nowhere to write the asks
      {"rbc-report", "poiseuille --cost missing.md -o out.html", "out.html"},
      {"rbc-archive", "field raw.h5 -o out.h5", "out.h5"},  // a run that wrote no field
      {"rbc-archive", "tally --runs tally --archive tally --profile p flux", ""},
      {"rbc-archive", "tally --runs tally --archive tally --profile p flux=c -o out.md", "out.md"},
      {"rbc-report", "poiseuille --table1 lacking.json -o out.html", "out.html"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.stage + " " + c.args);
    if (!c.output.empty()) write(c.output, "precious");
    const std::string args = c.args + (c.output.empty() ? "" : " --overwrite");
    const Result r = run(c.stage, args + (c.stage == "rbc-plot" ? " --script '" + source("figures/poiseuille.gp") + "'" : "") +
                                      (c.stage == "rbc-validate" ? " --criteria '" + source("study/seed/claims.toml") + "'" : ""));
    EXPECT_GT(r.status, 0) << r.err;  // a refusal, not a crash (-1: killed by a signal)
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.err.starts_with(c.stage + ":")) << r.err;
    if (!c.output.empty()) {
      EXPECT_EQ(read(c.output), "precious");
    }
    EXPECT_FALSE(fs::exists(dir / "runs")) << "rbc-study wrote cases from a bad study";
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    EXPECT_EQ(r.err.find("rerun make"), std::string::npos) << "a remedy for a file outside runs/: " << r.err;
  }
  // The same damaged files inside a run's folder: the refusal names the file and the remedy.
  fs::create_directories(dir / "runs" / "p" / "c");
  fs::copy_file(dir / "truncated_raw.h5", dir / "runs" / "p" / "c" / "raw.h5");
  fs::copy_file(dir / "truncated_init.h5", dir / "runs" / "p" / "c" / "init.h5");
  fs::copy_file(dir / "broken.json", dir / "runs" / "p" / "c" / "avg.json");
  for (const auto& [stage, args] : std::vector<std::pair<std::string, std::string>>{
           {"rbc-average", "runs/p/c/raw.h5 -o out.json"},
           {"rbc-simulate", "runs/p/c/init.h5 -o out.h5"},
           {"rbc-fit", "hematocrit runs/p/c/avg.json -o out.json"}}) {
    const Result r = run(stage, args);
    EXPECT_GT(r.status, 0) << stage;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("runs/p/c/"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("delete it and rerun make to remake it"), std::string::npos) << r.err;
  }
}

TEST_F(Pipeline, RbcReportShowsEveryFigureAndTheClaimsTable) {
  write("validation.md", "# claims\n\n| # | says | verdict |\n|---|---|---|\n| 1 | a <b> | **reproduced** |\n");
  ASSERT_EQ(run("rbc-report", "--profile smoke --validation validation.md poiseuille flux-hematocrit --studies '" +
                                    source("study") + "' -o index.html").status, 0);
  const std::string html = read("index.html");
  EXPECT_NE(html.find("<img src=\"poiseuille.png\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"flux-hematocrit.png\""), std::string::npos);
  EXPECT_NE(html.find("<td>reproduced</td>"), std::string::npos);
  // The page opens with the claims; each caption is the one its study declares.
  EXPECT_LT(html.find("<td>reproduced</td>"), html.find("<img src="));
  EXPECT_NE(html.find("Seed Fig. 4: cell flux Q_c/Q_0 against hematocrit"), std::string::npos);
  EXPECT_NE(html.find("The cell-free channel"), std::string::npos);
  EXPECT_NE(html.find("a &lt;b&gt;"), std::string::npos);  // table text is escaped
  expect_one_line_refusal(run("rbc-report", "nosuchfigure -o other.html"), "unknown figure");
  EXPECT_FALSE(fs::exists(dir / "other.html"));
}

}  // namespace
}  // namespace rbc::pipeline

namespace rbc::pipeline {
namespace {

// Every stage names its commit and the results version it makes (io/archive.hpp).
TEST_F(Pipeline, EveryStageHasAVersion) {
  for (const char* stage : {"rbc-study", "rbc-init", "rbc-simulate", "rbc-average", "rbc-fit", "rbc-plot", "rbc-validate",
                            "rbc-report", "rbc-archive"}) {
    const Result r = run(stage, "--version");
    EXPECT_EQ(r.status, 0) << stage;
    EXPECT_EQ(r.out.rfind(std::string(stage) + " ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("(results version " + std::to_string(io::results_version) + ")"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace rbc::pipeline
