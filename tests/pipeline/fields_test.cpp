// Field snapshots (run.field_every): written at the stated strains, read back with the shape
// of the lattice, and physically sound: the nodes inside cells cover the hematocrit, the
// density stays near 1, and the stream function's value at the upper wall (the flux through a
// section in the cells' frame) is the same at every x, as mass conservation demands. Then the
// streamlines figure is made from two such runs.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "io/run_files.hpp"
#include "observe/stream_function.hpp"
#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

TEST_F(Pipeline, FieldSnapshotsAreSoundAndMakeTheStreamlines) {
  for (const std::string eps : {"0.0", "53.0"}) {
    write("scene" + eps + ".toml", "[cells]\nhematocrit = 0.2\n[adhesion]\nenergy = " + eps +
                                       "\n[flow]\ncapillary = 9.0\nreynolds = 1.0\n[numerics]\n"
                                       "radius_lattice = 5.0\n[run]\nstrain = 2.0\noutput_every = 0.05\n"
                                       "snapshot_every = 1.0\nfield_every = 0.75\n");
    ASSERT_EQ(run("rbc-init", "scene" + eps + ".toml -o init" + eps + ".h5").status, 0);
    const Result sim = run("rbc-simulate", "init" + eps + ".h5 -o raw" + eps + ".h5 --quiet");
    ASSERT_EQ(sim.status, 0) << sim.err;
  }
  const io::RawSeries raw = io::read_raw((dir / "raw0.0.h5").string());
  // Strain 0, 0.75, 1.5 and the final state at 2 (not a multiple of the interval).
  ASSERT_EQ(raw.field_strain.size(), 4u);
  EXPECT_NEAR(raw.field_strain[1], 0.75, 1e-3);
  EXPECT_NEAR(raw.field_strain.back(), 2.0, 1e-9);
  EXPECT_NEAR(raw.snapshot_strain.back(), 2.0, 1e-9);
  const observe::FieldSnapshot f = raw.fields(3);
  const auto nodes = static_cast<std::size_t>(raw.header.parameters.nx * raw.header.parameters.ny);
  ASSERT_EQ(f.velocity_x.size(), nodes);
  const double inside = std::accumulate(f.inside.begin(), f.inside.end(), 0.0) / static_cast<double>(nodes);
  EXPECT_NEAR(inside, raw.header.parameters.hematocrit, 0.01);
  for (const double rho : f.density) ASSERT_NEAR(rho, 1.0, 0.01);

  const double u = observe::cells_velocity(f);
  EXPECT_GT(u, 0.5 * raw.header.parameters.mean_velocity);
  EXPECT_LT(u, raw.header.parameters.max_velocity);
  const std::vector<double> psi = observe::stream_function(f, u);
  const auto ny = static_cast<std::size_t>(raw.header.parameters.ny);
  double lo = 1e300, hi = -1e300, flux = 0;
  for (std::size_t x = 0; x < static_cast<std::size_t>(f.nx); ++x) {
    EXPECT_EQ(psi[x * (ny + 1)], 0.0);
    const double top = psi[x * (ny + 1) + ny] + u * static_cast<double>(ny);  // lab-frame flux
    lo = std::min(lo, top);
    hi = std::max(hi, top);
    flux += top / f.nx;
  }
  // Measured 1.2e-4 (the lattice's compressibility while cells move); a transposed or
  // mis-indexed field gives O(1).
  EXPECT_LT((hi - lo) / flux, 1e-3) << "flux through sections varies: " << lo << " ... " << hi;

  const Result plot = run("rbc-plot", "streamlines raw0.0.h5 raw53.0.h5 -o streamlines.pdf --script '" +
                                          source("figures/streamlines.gp") + "'");
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_TRUE(fs::exists(dir / "streamlines.png"));
  write("nofields.toml", "[cells]\nhematocrit = 0.2\n[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 0.1\n"
                         "output_every = 0.05\nsnapshot_every = 0.1\n[flow]\nreynolds = 1.0\n");
  ASSERT_EQ(run("rbc-init", "nofields.toml -o nf.h5").status, 0);
  ASSERT_EQ(run("rbc-simulate", "nf.h5 -o nf_raw.h5 --quiet").status, 0);
  const Result refused = run("rbc-plot", "streamlines nf_raw.h5 -o s2.pdf --script '" +
                                             source("figures/streamlines.gp") + "'");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("field_every"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace rbc::pipeline
