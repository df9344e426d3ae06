#include "contact/pair_list.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rbc::contact {

PairList::PairList(double length, double width, double range, double skin)
    : cells_(length, width, range + skin),
      length_(length),
      range2_(range * range),
      half_skin2_(0.25 * skin * skin) {
  if (!(skin >= 0)) throw std::invalid_argument("pair list needs a skin >= 0");
}

bool PairList::update(std::span<const membrane::Vec2> nodes, std::size_t group) {
  if (nodes.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("pair list: more nodes than 32-bit indices hold");
  bool rebuild = builds_ == 0 || nodes.size() != reference_.size();
  for (std::size_t k = 0; !rebuild && k < nodes.size(); ++k) {
    const membrane::Vec2 moved = nodes[k] - reference_[k];
    rebuild = moved.x * moved.x + moved.y * moved.y > half_skin2_;
  }
  if (!rebuild) return false;
  build(nodes, group);
  ++builds_;
  return true;
}

void PairList::restore(std::span<const membrane::Vec2> reference, std::size_t group,
                       std::size_t builds) {
  builds_ = builds;
  if (builds == 0) {
    pairs_.clear();
    reference_.clear();
    return;
  }
  build(reference, group);
}

void PairList::build(std::span<const membrane::Vec2> nodes, std::size_t group) {
  cells_.build(nodes, group);
  pairs_.clear();
  cells_.for_each_pair([&](std::size_t i, std::size_t j, membrane::Vec2 d) {
    // d.x is the raw difference of the unwrapped positions shifted by a whole number of
    // periods; floor(q + 1/2) finds it (inlined, where std::round is a library call: this
    // runs for every candidate pair of a rebuild).
    const double image =
        length_ * std::floor((d.x - (nodes[i].x - nodes[j].x)) / length_ + 0.5);
    pairs_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), image});
  });
  reference_.assign(nodes.begin(), nodes.end());
}

}  // namespace rbc::contact
