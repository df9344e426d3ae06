// rbc-simulate stops by itself once flux_ratio's relative standard error reaches the scene's
// target (run.target_error, not before run.min_strain, at most run.strain), and rbc-average
// then reports an error within the target; a target without cells in the channel is refused.
#include <nlohmann/json.hpp>

#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

TEST_F(Pipeline, ASuspensionStopsOnceItsFluxIsAsPreciseAsAsked) {
  write("scene.toml", "[cells]\nhematocrit = 0.2\n[flow]\nreynolds = 2.0\n[numerics]\n"
                      "radius_lattice = 5.0\n[run]\nstrain = 60.0\noutput_every = 0.1\n"
                      "snapshot_every = 5.0\ntarget_error = 0.02\nmin_strain = 5.0\n");
  ASSERT_EQ(run("rbc-init", "scene.toml -o init.h5").status, 0);
  const Result sim = run("rbc-simulate", "init.h5 -o raw.h5 --quiet");
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_NE(sim.err.find("stopped at strain"), std::string::npos) << sim.err;
  ASSERT_EQ(run("rbc-average", "raw.h5 -o avg.json").status, 0);
  const auto avg = nlohmann::json::parse(read("avg.json"));
  const double strain = avg["strain"].get<double>();
  EXPECT_GE(strain, 5.0);
  EXPECT_LT(strain, 60.0);
  const auto& flux = avg["flux_ratio"];
  EXPECT_LE(flux["stderr"].get<double>(), 0.02 * flux["mean"].get<double>());
  EXPECT_TRUE(avg["quality"]["flux_error_trusted"].get<bool>());

  write("shear.toml", "[flow]\nkind = \"shear\"\n[cells]\ncount = 1\n[run]\ntarget_error = 0.01\n");
  const Result refused = run("rbc-init", "shear.toml -o no.h5");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("target_error"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace rbc::pipeline
