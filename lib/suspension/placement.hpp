#pragma once
// Initial cells of a scene: membranes built at the scene's reduced area and R0
// (membrane::reduced_area_cell), placed in the channel.
#include <vector>

#include "membrane/vec2.hpp"
#include "units/lattice_parameters.hpp"
#include "units/scene.hpp"

namespace rbc::suspension {

/// One cell: at mid-length, on the centreline, long axis along the flow. Several cells:
/// refused (std::invalid_argument) until dense placement exists.
std::vector<membrane::Vec2> initial_cells(const units::Scene& scene,
                                          const units::LatticeParameters& p);

}  // namespace rbc::suspension
