// Bad input: a one-line reason, a non-zero exit, before any work, and nothing overwritten.
#include <cmath>

#include <nlohmann/json.hpp>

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
  ASSERT_EQ(run("rbc-fit", "table1 '" + source("study/table1.toml") + "' -o table1.json").status, 0);
  const auto fit = nlohmann::json::parse(read("table1.json"));
  EXPECT_EQ(fit["rows"].size(), 4u);
  EXPECT_TRUE(fit.contains("provenance"));
  expect_one_line_refusal(run("rbc-fit", "table1 '" + source("study/table1.toml") + "' -o table1.json"),
                          "exists");
  write("bad.json", "{\"case\": {}}");
  expect_one_line_refusal(run("rbc-fit", "hematocrit bad.json -o h.json"), "lacks");
  write("avg.json", "{}");
  expect_one_line_refusal(run("rbc-fit", "adhesion avg.json -o a.json"), "optimal_hematocrit");
  expect_one_line_refusal(run("rbc-fit", "optimum avg.json -o a.json"), "kind");
  EXPECT_FALSE(fs::exists(dir / "h.json"));
  EXPECT_FALSE(fs::exists(dir / "a.json"));
}

TEST_F(Pipeline, RbcReportShowsEveryFigureAndTheClaimsTable) {
  write("validation.md", "# claims\n\n| # | says | verdict |\n|---|---|---|\n| 1 | a <b> | **reproduced** |\n");
  ASSERT_EQ(run("rbc-report", "--profile smoke --validation validation.md poiseuille flux-hematocrit -o index.html").status, 0);
  const std::string html = read("index.html");
  EXPECT_NE(html.find("<img src=\"poiseuille.png\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"flux-hematocrit.png\""), std::string::npos);
  EXPECT_NE(html.find("<td>reproduced</td>"), std::string::npos);
  EXPECT_NE(html.find("a &lt;b&gt;"), std::string::npos);  // table text is escaped
  expect_one_line_refusal(run("rbc-report", "nosuchfigure -o other.html"), "unknown figure");
  EXPECT_FALSE(fs::exists(dir / "other.html"));
}

}  // namespace
}  // namespace rbc::pipeline
