#pragma once
// Analytic channel flows driven by a uniform body force g (force per volume), walls at y = 0
// and y = W, rho = 1. Nodes sit at y_j = j + 1/2 (half-way walls).
#include <vector>

#include "fluid/fluid_config.hpp"

namespace rbc::fluid {

/// Continuum Poiseuille profile u(y) = g y (W - y) / (2 eta).
double poiseuille(double g, double eta, double width, double y);

/// The exact steady solution of the lattice Boltzmann scheme with half-way bounce-back:
/// the continuum parabola plus a uniform slip
///     u_s = g (16 Lambda - 3) / (24 nu),   Lambda = (tau+ - 1/2)(tau- - 1/2),
/// which vanishes for TRT at Lambda = 3/16 and is Lambda = (tau - 1/2)^2 for BGK
/// (Ginzburg & d'Humieres, Phys. Rev. E 68, 066614, 2003; He et al., J. Stat. Phys. 87, 1997).
double lattice_poiseuille_slip(double g, double tau, Collision collision);

/// Magic parameter of a collision model at relaxation time tau.
double magic_parameter(double tau, Collision collision);

/// Mean of the exact lattice profile over the ny nodes: the cell-free flux P0 / W on this lattice.
double lattice_poiseuille_mean(double g, double tau, Collision collision, int ny);

/// A layer of fluid [from, to) with dynamic viscosity eta, for layered Poiseuille flow.
struct Layer {
  double from;
  double to;
  double eta;
};

/// Piecewise-parabolic Poiseuille profile through layers of different viscosity spanning [0, W]:
/// shear stress g (W/2 - y) is continuous, du/dy = g (W/2 - y) / eta(y), u(0) = 0.
double layered_poiseuille(double g, double width, const std::vector<Layer>& layers, double y);

}  // namespace rbc::fluid
