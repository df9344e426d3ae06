#pragma once
// Pair forces between membrane nodes of different cells (adhesion and contact,
// contact/pair_potential.hpp), found with a cell list.
#include <span>

#include "contact/cell_list.hpp"
#include "contact/pair_potential.hpp"

namespace rbc::contact {

/// Adds the pair forces to `forces` (one per node; nodes stored cell after cell, `per_cell`
/// each) and returns the pair energy. `list` must have been built on `nodes`.
double add_pair_forces(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                       const PairPotential& u, const CellList& list,
                       std::span<membrane::Vec2> forces);

/// Smallest distance between nodes of two different cells (minimum image in x), or infinity if
/// no pair is within the list's range: the membranes' separation where they are closest.
double closest_approach(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                        const CellList& list);

}  // namespace rbc::contact
