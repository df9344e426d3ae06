// Bad input: a one-line reason, a non-zero exit, before any work, and nothing overwritten.
#include <cmath>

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

}  // namespace
}  // namespace rbc::pipeline
