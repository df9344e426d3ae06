// The coupled step: the same result at any thread count (bit for bit, also for cells that
// straddle a thread's band of rows or the periodic edge), momentum bookkeeping of the spread
// forces, and the guards that stop a run.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "membrane/cell_shape.hpp"
#include "suspension/channel.hpp"

namespace rbc::suspension {
namespace {

// Two cells in a 60 x 40 channel with a body force: one across the middle row (the edge
// between two threads' bands), one across the periodic edge x = 0.
struct Small {
  units::Scene scene;
  units::LatticeParameters p;
  std::vector<membrane::Vec2> nodes;
  explicit Small(double lambda) {
    scene.channel.length = 1.5;
    scene.cells.count = 2;
    scene.cells.viscosity_contrast = lambda;
    scene.flow.reynolds = 5.0;
    scene.flow.capillary = 10.0;
    scene.numerics.radius_lattice = 40.0 / 7.5;
    p = units::derive(scene);
    for (const auto& [centre, angle] : {std::pair{membrane::Vec2{30.0, 20.0}, 1.2},
                                        std::pair{membrane::Vec2{1.0, 12.0}, 0.1}}) {
      const auto cell = membrane::reduced_area_cell(0.65, p.radius, p.nodes_per_cell, centre, angle);
      nodes.insert(nodes.end(), cell.begin(), cell.end());
    }
  }
  Suspension make() const {
    Suspension s(channel_config(scene, p), Cells(p.nodes_per_cell, nodes), coupling_config(scene, p));
    start_flow(s.fluid(), scene, p);
    return s;
  }
};

std::vector<membrane::Vec2> run(const Small& c, int threads, int steps) {
  omp_set_num_threads(threads);
  Suspension s = c.make();
  for (int i = 0; i < steps; ++i) s.step();
  omp_set_num_threads(1);
  const auto n = s.cells().nodes();
  return {n.begin(), n.end()};
}

TEST(CoupledStep, ThreadCountDoesNotChangeTheResultBitForBit) {
  for (const double lambda : {1.0, 10.0}) {
    const Small c(lambda);
    const auto one = run(c, 1, 300);
    const auto two = run(c, 2, 300);
    const auto three = run(c, 3, 300);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      ASSERT_EQ(one[k], two[k]) << "lambda " << lambda << " node " << k;
      ASSERT_EQ(one[k], three[k]) << "lambda " << lambda << " node " << k;
    }
    EXPECT_NE(one, c.nodes);  // the cells did move
  }
}

// The step's time breakdown adds up: every part non-negative, the parts together within the
// wall time around the steps (nothing between the laps is left out). Judged step by step, on
// the median step: a step that the machine preempted outside the laps (CI runs tests side by
// side) is one step, while a part left out of the laps would shift every step.
TEST(CoupledStep, StepTimesAccountForTheStepsWallTime) {
  const auto parts_sum = [](const StepTimes& t) {
    return t.forces + t.stencils + t.spreading + t.fluid + t.interpolation + t.interior;
  };
  for (const double lambda : {1.0, 10.0}) {
    Suspension s = Small(lambda).make();
    double wall = 0.0;
    std::vector<double> shares;
    for (int i = 0; i < 50; ++i) {
      const double before = parts_sum(s.step_times());
      const auto start = std::chrono::steady_clock::now();
      s.step();
      const double step = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      wall += step;
      shares.push_back((parts_sum(s.step_times()) - before) / step);
    }
    const StepTimes& t = s.step_times();
    EXPECT_EQ(t.steps, 50u);
    for (const double part : {t.forces, t.stencils, t.spreading, t.fluid, t.interpolation, t.interior})
      EXPECT_GE(part, 0.0);
    EXPECT_GT(t.fluid, 0.0);
    EXPECT_GT(t.forces, 0.0);
    EXPECT_LE(parts_sum(t), wall);
    std::nth_element(shares.begin(), shares.begin() + 25, shares.end());
    EXPECT_GT(shares[25], 0.9) << "the parts miss time spent in the step";
    EXPECT_LE(shares[25], 1.0);
  }
}

// Work a scene does not need is not done (issue 7): no cells, the plain fluid step (no force
// field, no coupled steps counted); lambda = 1, no relaxation-time field and no inside/outside
// fill; one cell, no pair list (never built); no adhesion, the pairs' range is the contact
// core's sigma, not the adhesion cut-off.
TEST(CoupledStep, WorkASceneDoesNotNeedIsNotDone) {
  Small two(1.0);
  {
    Suspension s(channel_config(two.scene, two.p), Cells(two.p.nodes_per_cell, {}), coupling_config(two.scene, two.p));
    s.step();
    EXPECT_FALSE(s.fluid().has_force_field());
    EXPECT_EQ(s.step_times().steps, 0u);
  }
  {
    Suspension s = two.make();
    s.step();
    EXPECT_TRUE(s.fluid().has_force_field());
    EXPECT_FALSE(s.fluid().has_tau_field());
    EXPECT_GT(s.state().pair_builds, 0u);
    EXPECT_EQ(s.coupling().pairs.range(), s.coupling().pairs.sigma);  // eps_bar = 0: contact only
  }
  {
    const std::vector<membrane::Vec2> first(two.nodes.begin(), two.nodes.begin() + two.p.nodes_per_cell);
    Suspension s(channel_config(two.scene, two.p), Cells(two.p.nodes_per_cell, first), coupling_config(two.scene, two.p));
    s.step();
    EXPECT_EQ(s.state().pair_builds, 0u);
  }
  {
    Small adhesive(1.0);
    adhesive.scene.adhesion.energy = 36.81;
    adhesive.p = units::derive(adhesive.scene);
    Suspension s = adhesive.make();
    EXPECT_EQ(s.coupling().pairs.range(), s.coupling().pairs.cutoff);
  }
  Suspension contrast = Small(10.0).make();
  contrast.step();
  EXPECT_TRUE(contrast.fluid().has_tau_field());
  EXPECT_GT(contrast.step_times().interior, 0.0);
}

TEST(CoupledStep, SpreadForceEqualsTheNodeForces) {
  const Small c(1.0);
  Suspension s = c.make();
  for (int i = 0; i < 20; ++i) s.step();
  // After a step the field holds the forces of that step's node positions; recompute them.
  const auto before = std::vector<membrane::Vec2>(s.cells().nodes().begin(), s.cells().nodes().end());
  s.step();
  double fx = 0.0, fy = 0.0;
  for (int y = 0; y < s.fluid().ny(); ++y)
    for (int x = 0; x < s.fluid().nx(); ++x) {
      fx += s.fluid().force_x()[s.fluid().node(x, y)];
      fy += s.fluid().force_y()[s.fluid().node(x, y)];
    }
  // Internal membrane forces sum to zero; only the wall repulsion could add (cells are far
  // from the walls here), so the spread total is zero to round-off.
  EXPECT_NEAR(fx, 0.0, 1e-14);
  EXPECT_NEAR(fy, 0.0, 1e-14);
  EXPECT_NE(before[0], s.cells().nodes()[0]);
}

TEST(CoupledStep, ANodeMovingTooFarStopsTheRunWithTheCellAndNode) {
  Small c(1.0);
  c.nodes[5].x += 0.8;  // a kink against a stiff membrane: an impossible jump in one step
  Small stiff = c;
  Suspension s(channel_config(stiff.scene, stiff.p), Cells(stiff.p.nodes_per_cell, stiff.nodes),
               [&] {
                 CouplingConfig k = coupling_config(stiff.scene, stiff.p);
                 k.membrane.stretching = 50.0;
                 return k;
               }());
  try {
    for (int i = 0; i < 5; ++i) s.step();
    FAIL() << "no guard tripped";
  } catch (const StepFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cell 0 node"), std::string::npos) << what;
    EXPECT_NE(what.find("in one step"), std::string::npos) << what;
  }
}

TEST(CoupledStep, ANodeCrossingAWallStopsTheRun) {
  Small c(1.0);
  for (membrane::Vec2& r : c.nodes) r.y -= 10.5;  // the second cell now dips to y ~ 0.2
  CouplingConfig k = coupling_config(c.scene, c.p);
  k.wall_strength = 0.0;  // nothing to hold it
  Suspension s(channel_config(c.scene, c.p), Cells(c.p.nodes_per_cell, c.nodes), k);
  s.fluid().initialise([](int, int) { return fluid::Moments{1.0, 0.0, -0.3}; });
  try {
    for (int i = 0; i < 5; ++i) s.step();
    FAIL() << "no guard tripped";
  } catch (const StepFailure& e) {
    EXPECT_NE(std::string(e.what()).find("crossed the wall y = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rbc::suspension
