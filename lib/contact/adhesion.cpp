#include "contact/adhesion.hpp"

#include <cmath>

namespace rbc::contact {

void add_pair_forces(const PairPotential& u, const PairList& pairs,
                     std::span<const membrane::Vec2> nodes, std::span<membrane::Vec2> forces) {
  pairs.for_each_pair(nodes, [&](std::size_t i, std::size_t j, membrane::Vec2 d) {
    const membrane::Vec2 f = u.force_over_r(d.x * d.x + d.y * d.y) * d;  // on i; -f on j
    forces[i] += f;
    forces[j] -= f;
  });
}

double pair_energy(const PairPotential& u, const PairList& pairs,
                   std::span<const membrane::Vec2> nodes) {
  double energy = 0.0;
  pairs.for_each_pair(nodes, [&](std::size_t, std::size_t, membrane::Vec2 d) {
    energy += u.energy(std::sqrt(d.x * d.x + d.y * d.y));
  });
  return energy;
}

}  // namespace rbc::contact
