// Scene -> lattice units: the dimensionless numbers are recovered from the lattice values,
// and impossible scenes are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "units/lattice_parameters.hpp"

namespace rbc::units {
namespace {

TEST(LatticeParameters, RecoverTheDimensionlessNumbers) {
  Scene s;
  s.flow.capillary = 9.0;
  s.flow.reynolds = 0.2;
  s.cells.viscosity_contrast = 10.0;
  s.adhesion.energy = 53.0;
  s.numerics.radius_lattice = 8.0;
  const LatticeParameters p = derive(s);
  EXPECT_EQ(p.ny, 60);  // W/R0 = 22.5/3 = 7.5
  EXPECT_EQ(p.nx, 240);
  EXPECT_DOUBLE_EQ(p.radius, 8.0);
  EXPECT_DOUBLE_EQ(p.tau_in, 5.5);
  EXPECT_NEAR(p.max_velocity * p.ny / p.viscosity, 0.2, 1e-14);                // Re
  EXPECT_NEAR(p.force * p.ny * p.ny / (8.0 * p.viscosity), p.max_velocity, 1e-18);  // Poiseuille
  EXPECT_NEAR(p.viscosity * p.shear_rate * std::pow(p.radius, 3) / p.bending_modulus, 9.0, 1e-12);
  EXPECT_NEAR(p.adhesion_density * p.radius * p.radius / p.bending_modulus, 53.0, 1e-12);
  EXPECT_NEAR(p.bending_constant * p.node_spacing / 4.0, p.bending_modulus, 1e-18);
  EXPECT_NEAR(p.lj_epsilon * p.adhesion_constant * p.sigma / (p.node_spacing * p.node_spacing),
              p.adhesion_density, 1e-15);
  EXPECT_NEAR(p.adhesion_constant, 1.640, 1e-3);  // measured for l0 = sigma/2, r_c = 2.5 sigma
  EXPECT_NEAR(p.adhesion_distance / p.sigma, 0.947, 1e-3);
  // Stiffnesses in units of (kappa/R0) max(1, Ca): at Ca = 9 the viscous scale.
  EXPECT_NEAR(p.stretching_constant, 100.0 * 9.0 * p.bending_modulus / p.radius, 1e-15);
  EXPECT_NEAR(p.area_constant, 1e5 * 9.0 * p.bending_modulus / p.radius, 1e-12);
  EXPECT_NEAR(p.wall_repulsion, 0.05 * p.stretching_constant / p.node_spacing, 1e-15);
  // The contact core's force at 0.8 sigma equals the wall repulsion at the wall.
  const double r = 0.8 * p.sigma, q = p.sigma / r;
  EXPECT_NEAR(p.contact_epsilon * 12.0 / r * (std::pow(q, 12) - std::pow(q, 6)), p.wall_repulsion,
              1e-12 * p.wall_repulsion);
  EXPECT_NEAR(p.perimeter / p.nodes_per_cell, p.node_spacing, 1e-15);
  EXPECT_NEAR((p.radius * p.radius) / std::pow(p.perimeter / (2 * std::numbers::pi), 2), 0.65,
              1e-14);
  EXPECT_NEAR(p.steps_per_strain * p.shear_rate, 1.0, 1e-14);
  Scene low = s;  // below Ca = 1 and eps_bar = 40 the bending scale kappa/R0 sets the stiffness
  low.flow.capillary = 0.5;
  low.adhesion.energy = 5.0;
  const LatticeParameters pl = derive(low);
  EXPECT_NEAR(pl.stretching_constant, 100.0 * pl.bending_modulus / pl.radius, 1e-15);
  Scene sticky = low;  // strong adhesion: eps_bar / 40 sets it
  sticky.adhesion.energy = 220.91;
  const LatticeParameters ps = derive(sticky);
  EXPECT_NEAR(ps.stretching_constant, 100.0 * 220.91 / 40.0 * ps.bending_modulus / ps.radius, 1e-14);
}

TEST(LatticeParameters, CellCountFromHematocrit) {
  Scene s;
  s.cells.hematocrit = 0.2;
  const LatticeParameters p = derive(s);
  const double one_cell = std::numbers::pi * 64.0 / (240.0 * 60.0);
  EXPECT_EQ(p.cells, std::lround(0.2 / one_cell));
  EXPECT_NEAR(p.hematocrit, static_cast<double>(p.cells) * one_cell, 1e-15);
  s.cells.hematocrit = 0.001;
  EXPECT_THROW(derive(s), std::invalid_argument);
}

TEST(LatticeParameters, RefusesHighMach) {
  Scene s;
  s.flow.reynolds = 100.0;  // u_m = 100 (1/6) / 60 = 0.28 -> Ma = 0.48
  try {
    derive(s);
    FAIL() << "Mach 0.48 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Mach"), std::string::npos) << e.what();
  }
}

TEST(LatticeParameters, RefusesTauAtOrBelowOneHalf) {
  Scene s;
  s.numerics.tau_out = 0.5;
  EXPECT_THROW(derive(s), std::invalid_argument);
}

}  // namespace
}  // namespace rbc::units
