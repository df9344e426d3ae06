// Two-viscosity Poiseuille flow: a central band of fluid with tau = 5.5 (lambda = 10) inside
// tau = 1 fluid, set through the per-node relaxation-time field, against the analytic
// piecewise-parabolic profile (shear stress continuous across the interfaces).
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/fluid.hpp"
#include "fluid/poiseuille.hpp"

namespace rbc::fluid {
namespace {

double band_error(Collision collision, int width) {
  FluidConfig c;
  c.nx = 2;
  c.ny = width;
  c.collision = collision;
  c.tau = 1.0;
  c.force_x = 1e-6;
  Fluid fluid(c);
  const double tau_in = 5.5;
  // Band of nodes j + 1/2 in (W/4, 3W/4): the interfaces lie half-way between nodes.
  auto tau = fluid.tau();
  for (int y = 0; y < width; ++y)
    for (int x = 0; x < c.nx; ++x)
      if (4 * y >= width && 4 * y < 3 * width) tau[fluid.node(x, y)] = tau_in;
  const double eta_out = d2q9::viscosity(c.tau);
  const double eta_in = d2q9::viscosity(tau_in);
  const double w = width;
  const std::vector<Layer> layers{
      {0.0, 0.25 * w, eta_out}, {0.25 * w, 0.75 * w, eta_in}, {0.75 * w, w, eta_out}};
  const int steps = static_cast<int>(30.0 * width * width / eta_out);
  for (int s = 0; s < steps; ++s) fluid.step();
  double e2 = 0.0, n2 = 0.0;
  for (int j = 0; j < width; ++j) {
    const double exact = layered_poiseuille(c.force_x, w, layers, j + 0.5);
    const double u = fluid.moments(0, j).ux;
    e2 += (u - exact) * (u - exact);
    n2 += exact * exact;
  }
  return std::sqrt(e2 / n2);
}

TEST(TwoViscosityPoiseuille, PiecewiseParabolicProfile) {
  const double trt32 = band_error(Collision::trt, 32);
  const double trt64 = band_error(Collision::trt, 64);
  const double bgk64 = band_error(Collision::bgk, 64);
  RecordProperty("trt_w32", std::to_string(trt32));
  RecordProperty("trt_w64", std::to_string(trt64));
  RecordProperty("bgk_w64", std::to_string(bgk64));
  std::cout << "relative L2 error: TRT W=32 " << trt32 << ", TRT W=64 " << trt64
            << ", BGK W=64 " << bgk64 << "\n";
  // With the viscosity jump half-way between nodes, TRT reproduces the piecewise parabola to
  // round-off; BGK's tau-dependent wall slip and interface error leave ~3.6e-3 at W = 64.
  EXPECT_LT(trt32, 1e-10);
  EXPECT_LT(trt64, 1e-10);
  EXPECT_GT(bgk64, 1e-3);
  EXPECT_LT(bgk64, 1e-2);
}

}  // namespace
}  // namespace rbc::fluid
