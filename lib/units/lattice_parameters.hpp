#pragma once
// The one place where a scene's physical and dimensionless parameters become lattice units
// (dx = dt = 1, rho0 = 1). Everything a solver needs follows from
// (R0, W/R0, L/W, Re, Ca, eps_bar, lambda, tau_out) as in docs/design.md:
//   W = round(R0 W/R0)           (channel rows; R0 is then W / (W/R0), so W/R0 stays exact)
//   nu0 = (tau_out - 1/2)/3      u_m = Re nu0 / W        g = 8 eta0 u_m / W^2
//   <gamma_dot> = 2 u_m / W      kappa = eta0 <gamma_dot> R0^3 / Ca
//   tau_in = 1/2 + lambda (tau_out - 1/2)
//   P = 2 pi R0 / sqrt(reduced area), N = round(P / spacing), l0 = P / N, k_b = 4 kappa / l0
//   k_l = K_l F, k_s = K_s F with F = (kappa / R0) max(1, Ca, eps_bar / 40)
//   (membrane_force_scale)
//   wall repulsion at the wall: wall_repulsion_strain k_l / l0
//   eps_adh = eps_bar kappa / R0^2, eps = eps_adh l0^2 / (C sigma), C the flat-membrane
//   constant of the cut-and-shifted potential at this l0/sigma and r_c/sigma, computed
//   (contact::flat_adhesion; 1.6863 in the continuum limit, 1.640 at the defaults)
//   contact core eps_c: its force at r = 0.8 sigma equals the wall repulsion at the wall
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "units/scene.hpp"

namespace rbc::units {

/// The wall pushes a node with the force that stretches an edge by this strain (5 %): far above
/// the membrane's working tensions (perimeter drifts stay below 1 %), so nodes stay off the wall.
inline constexpr double wall_repulsion_strain = 0.05;

/// Adhesion enters the membrane force scale as eps_bar / this. The adhesion tension stretches
/// the contact zones by an amount that grows with eps_bar / max(1, Ca); capping that ratio holds
/// the perimeter drift to a few per cent, where a lower cap would stiffen the springs so far
/// that the explicit coupling needs a smaller time step (a lower flow.reynolds). The drifts and
/// the stability bound are measured in docs/validation.md, "Membrane stiffness in dense suspensions".
inline constexpr double adhesion_stiffness_ratio = 40.0;

/// The membrane's force scale (energy): the largest of the bending scale kappa/R0, the viscous
/// scale eta0 <gamma_dot> R0^2 = Ca kappa / R0 and the adhesion scale eps_adh R0 / 40 =
/// (eps_bar / 40) kappa / R0. Stretching and area stiffnesses are given in its units, so one pair
/// of dimensionless values holds perimeter and area at every Ca and eps_bar.
inline double membrane_force_scale(double kappa, double radius, double capillary, double eps_bar) {
  double f = capillary > 1.0 ? capillary : 1.0;
  if (eps_bar / adhesion_stiffness_ratio > f) f = eps_bar / adhesion_stiffness_ratio;
  return kappa / radius * f;
}

/// Largest accepted Mach number u_m / cs (compressibility errors grow as Ma^2).
inline constexpr double max_mach = 0.1;

struct LatticeParameters {
  int nx = 0;                     ///< nodes along the channel, L = nx
  int ny = 0;                     ///< nodes across, W = ny
  double radius = 0;              ///< R0
  double tau_out = 0;             ///< relaxation time outside cells
  double tau_in = 0;              ///< relaxation time inside cells
  double viscosity = 0;           ///< eta0 = nu0 (rho0 = 1)
  double max_velocity = 0;        ///< u_m of the cell-free Poiseuille profile
  double mean_velocity = 0;       ///< ubar0 = 2 u_m / 3
  double mach = 0;                ///< u_m / cs
  double force = 0;               ///< body force density g (0 in shear flow)
  double shear_rate = 0;          ///< <gamma_dot> = 2 u_m / W
  double bending_modulus = 0;     ///< kappa
  std::int64_t cells = 0;         ///< number of cells
  double hematocrit = 0;          ///< achieved phi = n pi R0^2 / (L W)
  double perimeter = 0;           ///< cell perimeter P
  int nodes_per_cell = 0;         ///< N
  double node_spacing = 0;        ///< l0 = P / N
  double bending_constant = 0;    ///< k_b = 4 kappa / l0
  double stretching_constant = 0; ///< k_l
  double area_constant = 0;       ///< k_s
  double cell_area = 0;           ///< s0 = pi R0^2
  double wall_repulsion = 0;      ///< wall force on a node at the wall
  double wall_speed = 0;          ///< shear flow: walls move at -+ wall_speed (= u_m); else 0
  double adhesion_density = 0;    ///< eps_adh (energy per length)
  double sigma = 0;               ///< Lennard-Jones sigma
  double cutoff = 0;              ///< r_c
  double adhesion_constant = 0;   ///< C in eps_adh = C eps sigma / l0^2 (measured for this l0)
  double adhesion_distance = 0;   ///< d*: membrane separation of two flat adhered membranes
  double lj_epsilon = 0;          ///< Lennard-Jones well depth eps
  double contact_epsilon = 0;     ///< eps_c of the repulsive contact core
  double steps_per_strain = 0;    ///< 1 / <gamma_dot>
  std::int64_t steps = 0;         ///< run length
  std::int64_t output_interval = 0;    ///< steps between time-series samples
  std::int64_t snapshot_interval = 0;  ///< steps between snapshots
  std::int64_t field_interval = 0;     ///< steps between field snapshots; 0: none
};

/// Derives lattice parameters; throws std::invalid_argument with a one-line reason when the
/// scene is impossible on a lattice (tau <= 1/2, Mach above max_mach, a hematocrit that gives
/// no cell, a run too long to count).
LatticeParameters derive(const Scene& scene);

/// Every derived parameter by name, for run-file attributes and reports.
std::vector<std::pair<std::string, double>> named_values(const LatticeParameters& p);

}  // namespace rbc::units
