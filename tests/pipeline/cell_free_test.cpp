// The cell-free channel through every stage: study -> scene -> init -> raw -> avg -> figure.
#include <nlohmann/json.hpp>

#include <cmath>

#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

TEST_F(Pipeline, CellFreeChannelEndToEnd) {
  const std::string profile = write("tiny.toml",
                                    "[numerics]\nradius_lattice = 3.0\n"
                                    "[run]\nstrain = 0.6\noutput_every = 0.005\n");
  ASSERT_EQ(run("rbc-study", "'" + source("study/poiseuille.toml") + "' --profile " + profile +
                                 " --runs runs --make runs/poiseuille.mk")
                .status,
            0);
  const std::string fragment = read("runs/poiseuille.mk");
  EXPECT_NE(fragment.find("poiseuille_CASES := runs/ca25_lam1_eps0_phi0"), std::string::npos)
      << fragment;
  const std::string c = "runs/ca25_lam1_eps0_phi0";
  const auto scene_time = fs::last_write_time(dir / c / "scene.toml");
  // Rerunning an unchanged study leaves the scene untouched (so Make reruns nothing).
  ASSERT_EQ(run("rbc-study", "'" + source("study/poiseuille.toml") + "' --profile " + profile +
                                 " --runs runs")
                .status,
            0);
  EXPECT_EQ(fs::last_write_time(dir / c / "scene.toml"), scene_time);

  ASSERT_EQ(run("rbc-init", c + "/scene.toml -o " + c + "/init.h5").status, 0);
  const Result sim = run("rbc-simulate", c + "/init.h5 -o " + c + "/raw.h5 --progress-every 0.001");
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_NE(sim.err.find("MLUPS"), std::string::npos) << "no progress line";
  EXPECT_NE(sim.err.find("ETA"), std::string::npos);
  ASSERT_EQ(run("rbc-average", c + "/raw.h5 -o " + c + "/avg.json").status, 0);

  const auto avg = nlohmann::json::parse(read(c + "/avg.json"));
  const double rv = avg["relative_viscosity"]["mean"];
  const double rv_err = avg["relative_viscosity"]["stderr"];
  // 1 within its error; 1e-10 allows for round-off accumulated over the run (mass drifts by
  // ~1e-12 relative over 1e5 steps), which no statistical error can show.
  EXPECT_LE(std::abs(rv - 1.0), 3.0 * rv_err + 1e-10) << rv << " +- " << rv_err;
  EXPECT_LT(avg["quality"]["mass_drift"].get<double>(), 1e-11);
  EXPECT_GT(avg["steady_from"].get<double>(), 0.0);
  EXPECT_EQ(avg["cells"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(avg["flux_ratio"]["mean"].get<double>(), 0.0);
  const auto& profile_y = avg["velocity_profile"]["y"];
  const auto& profile_u = avg["velocity_profile"]["u"];
  ASSERT_EQ(profile_y.size(), 23u);  // W = round(3 * 7.5) = 23 rows
  for (std::size_t j = 0; j < profile_y.size(); ++j) {
    const double y = profile_y[j];
    // TRT (the default) has the exact parabola as its steady state; W = 22 is the lattice
    // width, so the continuum u_m = g W^2 / (8 eta) is the one the scene's Re fixed.
    // (The bound is the transient left at strain 0.6: exp(-t / (W^2 / pi^2 nu)).)
    EXPECT_NEAR(profile_u[j].get<double>(), 4.0 * y * (1.0 - y), 1e-8) << "y/W = " << y;
  }

  const Result plot = run("rbc-plot", "poiseuille " + c + "/avg.json -o fig.pdf --script '" +
                                          source("figures/poiseuille.gp") + "'");
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_GT(fs::file_size(dir / "fig.pdf"), 1000u);
  EXPECT_GT(fs::file_size(dir / "fig.png"), 1000u);
  EXPECT_NE(read("tables/poiseuille.dat").find("analytic"), std::string::npos);
}

}  // namespace
}  // namespace rbc::pipeline
