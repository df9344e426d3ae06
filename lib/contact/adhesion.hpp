#pragma once
// Pair forces between membrane nodes of different cells (adhesion and contact,
// contact/pair_potential.hpp), found with a cell list.
#include <span>

#include "contact/cell_list.hpp"
#include "contact/pair_potential.hpp"

namespace rbc::contact {

/// Adds the pair forces to `forces` (one per node). `list` must have been built on the nodes
/// with their cells as groups (build(nodes, nodes_per_cell)), so only pairs of different cells
/// interact.
void add_pair_forces(const PairPotential& u, const CellList& list, std::span<membrane::Vec2> forces);

/// The pair energy of the same pairs (for tests and diagnostics; the time step needs none).
double pair_energy(const PairPotential& u, const CellList& list);

}  // namespace rbc::contact
