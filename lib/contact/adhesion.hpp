#pragma once
// Pair forces between membrane nodes of different cells (adhesion and contact,
// contact/pair_potential.hpp), over a Verlet pair list.
#include <span>

#include "contact/pair_list.hpp"
#include "contact/pair_potential.hpp"

namespace rbc::contact {

/// Adds the pair forces to `forces` (one per node). `pairs` must be up to date for `nodes`
/// (update(nodes, nodes_per_cell)), so only pairs of different cells interact.
void add_pair_forces(const PairPotential& u, const PairList& pairs,
                     std::span<const membrane::Vec2> nodes, std::span<membrane::Vec2> forces);

/// The pair energy of the same pairs (for tests and diagnostics; the time step needs none).
double pair_energy(const PairPotential& u, const PairList& pairs,
                   std::span<const membrane::Vec2> nodes);

}  // namespace rbc::contact
