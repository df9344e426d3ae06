#include "contact/pair_list.hpp"

#include <algorithm>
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
  if (builds_ > 0 && nodes.size() == reference_.size()) {
    // The largest squared move, without an early exit: a loop the compiler vectorises (the list
    // mostly stays, so an exit would rarely be taken early). A NaN move is not the largest.
    double largest = 0.0;
#pragma omp simd reduction(max : largest)
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const membrane::Vec2 moved = nodes[k] - reference_[k];
      const double d2 = moved.x * moved.x + moved.y * moved.y;
      largest = d2 > largest ? d2 : largest;
    }
    if (!(largest > half_skin2_)) return false;
  }
  build(nodes, group);
  ++builds_;
  return true;
}

void PairList::restore(std::span<const membrane::Vec2> reference, std::size_t group,
                       std::size_t builds) {
  builds_ = builds;
  if (builds == 0) {
    runs_.clear();
    size_ = 0;
    reference_.clear();
    return;
  }
  build(reference, group);
}

void PairList::build(std::span<const membrane::Vec2> nodes, std::size_t group) {
  cells_.build(nodes, group);
  found_.clear();
  cells_.for_each_pair([&](std::size_t i, std::size_t j, membrane::Vec2 d) {
    // d.x is the raw difference of the unwrapped positions shifted by a whole number of
    // periods; floor(q + 1/2) finds it (inlined, where std::round is a library call: this
    // runs for every candidate pair of a rebuild).
    const double image =
        length_ * std::floor((d.x - (nodes[i].x - nodes[j].x)) / length_ + 0.5);
    found_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), image});
  });
  // The bins' order is fixed but scatters the partners of a node; sorted by (i, j) they fall
  // into runs of consecutive j. (i, j) are unique, so the order does not depend on the sort.
  std::sort(found_.begin(), found_.end(),
            [](const Entry& a, const Entry& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  runs_.clear();
  for (const Entry& e : found_) {
    if (!runs_.empty()) {
      Run& last = runs_.back();
      const std::uint32_t next = last.j + last.count;
      if (last.i == e.i && last.shift == e.shift && e.j == next) {
        ++last.count;
        continue;
      }
    }
    runs_.push_back({e.i, e.j, 1, e.shift});
  }
  size_ = found_.size();
  reference_.assign(nodes.begin(), nodes.end());
}

}  // namespace rbc::contact
