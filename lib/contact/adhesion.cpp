#include "contact/adhesion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbc::contact {

double add_pair_forces(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                       const PairPotential& u, const CellList& list,
                       std::span<membrane::Vec2> forces) {
  double energy = 0.0;
  list.for_each_pair(nodes, [&](std::size_t i, std::size_t j, membrane::Vec2 d) {
    if (i / per_cell == j / per_cell) return;  // same cell: the membrane model's business
    const double r2 = d.x * d.x + d.y * d.y;
    const membrane::Vec2 f = u.force_over_r(r2) * d;  // on i; -f on j (action = reaction)
    forces[i] += f;
    forces[j] -= f;
    energy += u.energy(std::sqrt(r2));
  });
  return energy;
}

double closest_approach(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                        const CellList& list) {
  double closest = std::numeric_limits<double>::infinity();
  list.for_each_pair(nodes, [&](std::size_t i, std::size_t j, membrane::Vec2 d) {
    if (i / per_cell != j / per_cell) closest = std::min(closest, std::sqrt(d.x * d.x + d.y * d.y));
  });
  return closest;
}

}  // namespace rbc::contact
