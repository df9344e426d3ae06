// Mass is conserved to round-off; in a fully periodic box the total momentum grows by exactly
// the applied force per step (Guo forcing adds F, half in the source, half through u).
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fluid.hpp"

namespace rbc::fluid {
namespace {

std::pair<double, double> momentum(const Fluid& f) {
  double px = 0.0, py = 0.0;
  for (int y = 0; y < f.ny(); ++y)
    for (int x = 0; x < f.nx(); ++x)
      for (std::size_t i = 0; i < d2q9::Q; ++i) {
        px += f.populations().pulled(i, x, y) * d2q9::cx[i];
        py += f.populations().pulled(i, x, y) * d2q9::cy[i];
      }
  return {px, py};
}

TEST(Conservation, MassOverTenThousandStepsInTheChannel) {
  for (const Collision collision : {Collision::bgk, Collision::trt}) {
    FluidConfig c;
    c.nx = 24;
    c.ny = 16;
    c.collision = collision;
    c.tau = 0.9;
    c.force_x = 1e-5;
    c.wall_speed_top = 0.01;
    Fluid fluid(c);
    auto tau = fluid.tau();  // with a per-node field and a per-node force, as cells will use
    auto fx = fluid.force_x();
    for (int x = 0; x < c.nx; ++x) {
      tau[fluid.node(x, 8)] = 3.0;
      fx[fluid.node(x, 4)] = 1e-5 * std::sin(x);
    }
    const double m0 = fluid.mass();
    for (int s = 0; s < 10000; ++s) fluid.step();
    // Round-off: at most a few ulps per step (seen: 5e-13 after 1e4 steps); a leaking
    // boundary loses ~1e-6 and more.
    EXPECT_NEAR(fluid.mass() / m0, 1.0, 1e4 * 4.0 * 2.2e-16) << to_string(collision);
  }
}

TEST(Conservation, MomentumGrowsByTheForceInAPeriodicBox) {
  for (const Collision collision : {Collision::bgk, Collision::trt}) {
    FluidConfig c;
    c.nx = 20;
    c.ny = 12;
    c.collision = collision;
    c.cross = CrossBoundary::periodic;
    c.tau = 0.7;
    c.force_x = 2e-6;
    c.force_y = -1e-6;
    Fluid fluid(c);
    auto fx = fluid.force_x();
    auto fy = fluid.force_y();
    double extra_x = 0.0, extra_y = 0.0;
    for (int x = 0; x < c.nx; ++x) {
      fx[fluid.node(x, 3)] = 1e-6 * std::cos(x);
      fy[fluid.node(x, 7)] = 1e-6 * std::sin(x);
      extra_x += 1e-6 * std::cos(x);
      extra_y += 1e-6 * std::sin(x);
    }
    const double nodes = c.nx * c.ny;
    const auto [px0, py0] = momentum(fluid);
    const int steps = 1000;
    for (int s = 0; s < steps; ++s) fluid.step();
    const auto [px, py] = momentum(fluid);
    const double expected_x = steps * (c.force_x * nodes + extra_x);
    const double expected_y = steps * (c.force_y * nodes + extra_y);
    EXPECT_NEAR((px - px0) / expected_x, 1.0, 1e-10) << to_string(collision);
    EXPECT_NEAR((py - py0) / expected_y, 1.0, 1e-10) << to_string(collision);
  }
}

}  // namespace
}  // namespace rbc::fluid
