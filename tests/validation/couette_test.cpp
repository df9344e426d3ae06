// Plane Couette flow: the top wall slides at U (moving-wall bounce-back), the bottom rests.
// The exact profile u_x = U y / W is linear, so the lattice reproduces it to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fluid.hpp"

namespace rbc::fluid {
namespace {

double couette_error(Collision collision, double tau) {
  FluidConfig c;
  c.nx = 3;
  c.ny = 16;
  c.collision = collision;
  c.tau = tau;
  c.wall_speed_top = 0.01;
  Fluid fluid(c);
  const int steps = static_cast<int>(12.0 * c.ny * c.ny / d2q9::viscosity(tau));
  for (int s = 0; s < steps; ++s) fluid.step();
  double worst = 0.0;
  for (int j = 0; j < c.ny; ++j) {
    const Moments m = fluid.moments(1, j);
    worst = std::max(worst, std::abs(m.ux - c.wall_speed_top * (j + 0.5) / c.ny));
    worst = std::max(worst, std::abs(m.uy));
  }
  return worst / c.wall_speed_top;
}

TEST(Couette, LinearProfileToRoundOff) {
  // Round-off accumulated over the ~1e5 steps to steady state (seen: up to 8e-12); a wrong
  // moving-wall term shows at the 1e-2 level.
  EXPECT_LT(couette_error(Collision::bgk, 1.0), 1e-10);
  EXPECT_LT(couette_error(Collision::bgk, 5.5), 1e-10);
  EXPECT_LT(couette_error(Collision::trt, 0.6), 1e-10);
  EXPECT_LT(couette_error(Collision::trt, 5.5), 1e-10);
}

}  // namespace
}  // namespace rbc::fluid
