// One cell through every stage: the single-cell study (shear, lambda = 1 and 10) -> scenes ->
// init -> raw (cell series, membrane snapshots) -> avg.json (dynamics, quality) -> figure; and a
// channel scene with count = 1 for the channel observables; a dense suspension end to end.
#include <nlohmann/json.hpp>

#include <cmath>

#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

TEST_F(Pipeline, SingleCellInShearEndToEnd) {
  // R0 = 10 is pinned by the study; a short run suffices to test the plumbing.
  const std::string profile = write("tiny.toml", "[run]\nstrain = 0.3\noutput_every = 0.01\n"
                                                 "snapshot_every = 0.1\n");
  ASSERT_EQ(run("rbc-study", "'" + source("study/single-cell.toml") + "' --profile " + profile +
                                 " --runs runs --make runs/single-cell.mk")
                .status,
            0);
  std::vector<std::string> raws;
  for (const char* lambda : {"1", "10"}) {
    const std::string c = std::string("runs/ca1_lam") + lambda +
                          "_eps0_n1_length1.5_width_um24_kindshear_reynolds3.2_radius_lattice10";
    ASSERT_TRUE(fs::exists(dir / c / "scene.toml")) << read("runs/single-cell.mk");
    ASSERT_EQ(run("rbc-init", c + "/scene.toml -o " + c + "/init.h5").status, 0);
    const Result sim = run("rbc-simulate", c + "/init.h5 -o " + c + "/raw.h5 --quiet");
    ASSERT_EQ(sim.status, 0) << sim.err;
    ASSERT_EQ(run("rbc-average", c + "/raw.h5 -o " + c + "/avg.json").status, 0);
    const auto avg = nlohmann::json::parse(read(c + "/avg.json"));
    EXPECT_EQ(avg["cells"].get<int>(), 1);
    EXPECT_TRUE(avg["flux_ratio"].is_null());  // no flux to normalise in shear
    EXPECT_TRUE(avg["dynamics"]["inclination"].contains("mean"));
    EXPECT_LT(avg["dynamics"]["membrane_rate"].get<double>(), 0.0);  // clockwise circulation
    EXPECT_GT(avg["quality"]["perimeter_drift"].get<double>(), 0.0);
    EXPECT_LT(avg["quality"]["area_drift"].get<double>(), 1e-3);
    EXPECT_LT(avg["quality"]["perimeter_drift"].get<double>(), 1e-2);
    raws.push_back(c + "/raw.h5");
  }
  const Result plot = run("rbc-plot", "single-cell " + raws[0] + " " + raws[1] +
                                          " -o fig.pdf --script '" +
                                          source("figures/single-cell.gp") + "'");
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_GT(fs::file_size(dir / "fig.png"), 1000u);
  EXPECT_NE(read("tables/single-cell-shapes-1.dat").find("# strain 0.300"), std::string::npos);
}

TEST_F(Pipeline, OneCellInTheChannel) {
  write("scene.toml", "[cells]\ncount = 1\n[channel]\nlength = 1.0\n[flow]\nreynolds = 2.0\n"
                      "[numerics]\nradius_lattice = 4.0\n[run]\nstrain = 2.0\noutput_every = 0.02\n");
  ASSERT_EQ(run("rbc-init", "scene.toml -o init.h5").status, 0);
  const Result sim = run("rbc-simulate", "init.h5 -o raw.h5 --quiet --threads 2");
  ASSERT_EQ(sim.status, 0) << sim.err;
  ASSERT_EQ(run("rbc-average", "raw.h5 -o avg.json").status, 0);
  const auto avg = nlohmann::json::parse(read("avg.json"));
  // On the centreline the cell moves faster than the mean flow and slower than u_m = 1.5 ubar0.
  const double v = avg["cell_velocity"]["mean"];
  EXPECT_GT(v, 1.0);
  EXPECT_LT(v, 1.5);
  EXPECT_NEAR(avg["flux_ratio"]["mean"].get<double>(), avg["hematocrit"].get<double>() * v, 1e-12);
  EXPECT_GT(avg["relative_viscosity"]["mean"].get<double>(), 1.0);  // a cell adds resistance
  EXPECT_NEAR(avg["normalized_viscosity"]["mean"].get<double>(),
              (avg["relative_viscosity"]["mean"].get<double>() - 1.0) / avg["hematocrit"].get<double>(),
              1e-12);
  EXPECT_NEAR(avg["dynamics"]["lateral_position"]["mean"].get<double>(), 0.5, 1e-6);
  double covered = 0.0;
  for (const auto& phi : avg["concentration_profile"]["phi"]) covered += phi.get<double>();
  // The mean over rows of the covered fraction is (nodes inside) / (nx ny), the area fraction.
  EXPECT_NEAR(covered / avg["case"]["width"].get<double>(), avg["hematocrit"].get<double>(), 0.02);
}

TEST_F(Pipeline, ADenseSuspensionRunsAndAnImpossibleOneIsRefused) {
  write("dense.toml", "[cells]\nhematocrit = 0.4\nseed = 3\n[adhesion]\nenergy = 36.81\n[flow]\n"
                      "reynolds = 2.0\n[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 0.2\n"
                      "output_every = 0.01\nsnapshot_every = 0.1\n");
  ASSERT_EQ(run("rbc-init", "dense.toml -o init.h5").status, 0);
  const Result sim = run("rbc-simulate", "init.h5 -o raw.h5 --quiet --threads 2");
  ASSERT_EQ(sim.status, 0) << sim.err;
  ASSERT_EQ(run("rbc-average", "raw.h5 -o avg.json").status, 0);
  const auto avg = nlohmann::json::parse(read("avg.json"));
  EXPECT_GT(avg["cells"].get<int>(), 10);
  EXPECT_NEAR(avg["hematocrit"].get<double>(), 0.4, 0.01);
  EXPECT_EQ(avg["case"]["seed"].get<int>(), 3);  // replicas are told apart by it (rbc-fit tradeoff)
  EXPECT_LT(avg["quality"]["area_drift"].get<double>(), 1e-2);
  const auto& agg = avg["aggregation"];
  EXPECT_GE(agg["clusters"]["mean"].get<double>(), 1.0);
  EXPECT_LE(agg["clusters"]["mean"].get<double>(), avg["cells"].get<double>());
  EXPECT_GE(agg["aggregated_fraction"]["mean"].get<double>(), 0.0);
  EXPECT_GE(agg["breakups_per_strain"].get<double>(), 0.0);

  write("impossible.toml", "[cells]\nhematocrit = 0.7\n");
  const Result init = run("rbc-init", "impossible.toml -o no.h5");
  EXPECT_EQ(init.status, 1);
  EXPECT_NE(init.err.find("cells"), std::string::npos) << init.err;
  EXPECT_EQ(init.err.find('\n'), init.err.size() - 1) << "one line: " << init.err;
  EXPECT_FALSE(fs::exists(dir / "no.h5"));
}

}  // namespace
}  // namespace rbc::pipeline
