#pragma once
// The channel of a scene: periodic in x, walls at y = 0 and y = W; driven by the body force g
// (flow.kind = "channel") or by walls moving at -+u_m (flow.kind = "shear").
#include "fluid/fluid.hpp"
#include "suspension/suspension.hpp"
#include "units/lattice_parameters.hpp"
#include "units/scene.hpp"

namespace rbc::suspension {

fluid::FluidConfig channel_config(const units::Scene& scene, const units::LatticeParameters& p);

/// The membrane, kernel, wall repulsion and interior viscosity of a scene's cells.
CouplingConfig coupling_config(const units::Scene& scene, const units::LatticeParameters& p);

/// The initial flow: rho = 1 and the cell-free profile, u_x = 4 u_m y(W-y)/W^2 in the channel
/// (the seed's start), u_x = u_m (2y/W - 1) in shear.
void start_flow(fluid::Fluid& fluid, const units::Scene& scene, const units::LatticeParameters& p);

/// Cell-free flux per unit width P0 / W on this lattice: the exact discrete steady solution
/// (fluid::lattice_poiseuille_mean), not the continuum 2 u_m / 3 — they differ by BGK's slip.
double cell_free_mean_velocity(const units::Scene& scene, const units::LatticeParameters& p);

}  // namespace rbc::suspension
