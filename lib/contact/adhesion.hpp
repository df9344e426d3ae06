#pragma once
// Pair forces between membrane nodes of different cells (adhesion and contact,
// contact/pair_potential.hpp), found with a cell list.
#include <span>

#include "contact/cell_list.hpp"
#include "contact/pair_potential.hpp"

namespace rbc::contact {

/// Adds the pair forces to `forces` (one per node; nodes stored cell after cell, `per_cell`
/// each). `list` must have been built on `nodes`.
void add_pair_forces(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                     const PairPotential& u, const CellList& list,
                     std::span<membrane::Vec2> forces);

/// The pair energy of the same pairs (for tests and diagnostics; the time step needs none).
double pair_energy(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                   const PairPotential& u, const CellList& list);

}  // namespace rbc::contact
