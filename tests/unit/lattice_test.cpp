// The D2Q9 descriptor: the moment identities that make it recover Navier-Stokes.
#include <gtest/gtest.h>

#include "lattice/d2q9.hpp"

namespace rbc::d2q9 {
namespace {

TEST(D2Q9, WeightsAndIsotropy) {
  double w0 = 0, wx = 0, wy = 0, wxx = 0, wyy = 0, wxy = 0, wxxxx = 0, wxxyy = 0;
  for (std::size_t i = 0; i < Q; ++i) {
    w0 += w[i];
    wx += w[i] * cx[i];
    wy += w[i] * cy[i];
    wxx += w[i] * cx[i] * cx[i];
    wyy += w[i] * cy[i] * cy[i];
    wxy += w[i] * cx[i] * cy[i];
    wxxxx += w[i] * cx[i] * cx[i] * cx[i] * cx[i];
    wxxyy += w[i] * cx[i] * cx[i] * cy[i] * cy[i];
  }
  EXPECT_DOUBLE_EQ(w0, 1.0);
  EXPECT_DOUBLE_EQ(wx, 0.0);
  EXPECT_DOUBLE_EQ(wy, 0.0);
  EXPECT_DOUBLE_EQ(wxx, cs2);
  EXPECT_DOUBLE_EQ(wyy, cs2);
  EXPECT_DOUBLE_EQ(wxy, 0.0);
  EXPECT_DOUBLE_EQ(wxxxx, 3.0 * cs2 * cs2);
  EXPECT_DOUBLE_EQ(wxxyy, cs2 * cs2);
}

TEST(D2Q9, OppositeReversesVelocity) {
  for (std::size_t i = 0; i < Q; ++i) {
    EXPECT_EQ(cx[opposite[i]], -cx[i]);
    EXPECT_EQ(cy[opposite[i]], -cy[i]);
    EXPECT_EQ(opposite[opposite[i]], i);
    EXPECT_EQ(w[opposite[i]], w[i]);
  }
}

TEST(D2Q9, EquilibriumMoments) {
  const double rho = 1.03, ux = 0.04, uy = -0.02;
  double m = 0, jx = 0, jy = 0, pxx = 0, pxy = 0, pyy = 0;
  for (std::size_t i = 0; i < Q; ++i) {
    const double f = equilibrium(i, rho, ux, uy);
    m += f;
    jx += f * cx[i];
    jy += f * cy[i];
    pxx += f * cx[i] * cx[i];
    pxy += f * cx[i] * cy[i];
    pyy += f * cy[i] * cy[i];
  }
  EXPECT_NEAR(m, rho, 1e-15);
  EXPECT_NEAR(jx, rho * ux, 1e-15);
  EXPECT_NEAR(jy, rho * uy, 1e-15);
  EXPECT_NEAR(pxx, rho * (cs2 + ux * ux), 1e-15);
  EXPECT_NEAR(pxy, rho * ux * uy, 1e-15);
  EXPECT_NEAR(pyy, rho * (cs2 + uy * uy), 1e-15);
}

TEST(D2Q9, ViscosityRelation) {
  EXPECT_DOUBLE_EQ(viscosity(1.0), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(relaxation_time(viscosity(5.5)), 5.5);
}

}  // namespace
}  // namespace rbc::d2q9
