#pragma once
// Initial cells of a scene: membranes built at the scene's reduced area and R0
// (membrane::reduced_area_cell), placed in the channel without overlap.
//
// One cell: at mid-length on the centreline, long axis along the flow. Several: random
// positions and orientations, deterministic from cells.seed, with every membrane node at least
// 0.9 sigma (nearly the contact core's range, so the contact force at the start is weak) from
// any node of another cell and the kernel's half-width (no wall force and no truncated stencil
// at the start) from the walls (placement_clearance):
//   1. random sequential addition: each cell tries random positions and orientations;
//   2. if that jams (dense suspensions), the cells start instead from a sheared hexagonal
//      packing of ellipses (the densest arrangement of equal ellipses), a random choice of its
//      sites, which Monte Carlo moves (random shifts and turns, accepted when the clearances
//      hold) then randomise.
// A hematocrit that neither reaches is refused with the reason.
#include <cstdint>
#include <vector>

#include "membrane/vec2.hpp"
#include "units/lattice_parameters.hpp"
#include "units/scene.hpp"

namespace rbc::suspension {

std::vector<membrane::Vec2> initial_cells(const units::Scene& scene,
                                          const units::LatticeParameters& p);

/// Clearances the placement guarantees (lattice units).
struct Clearance {
  double cells;  ///< smallest node distance between different cells
  double wall;   ///< smallest node distance to a wall
};
Clearance placement_clearance(const units::Scene& scene, const units::LatticeParameters& p);

}  // namespace rbc::suspension
