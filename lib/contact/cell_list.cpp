#include "contact/cell_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace rbc::contact {

CellList::CellList(double length, double width, double range)
    : length_(length), width_(width), range2_(range * range) {
  if (!(range > 0) || !(length > 0) || !(width > 0))
    throw std::invalid_argument("cell list needs a positive range and channel size");
  // Bins no smaller than 4 lattice units: a membrane crossing a smaller bin leaves fewer than
  // two nodes in it, and the per-bin loop overhead outgrows the distances saved.
  const double side = std::max(range, 4.0);
  bins_x_ = static_cast<int>(std::floor(length / side));
  // Three bins at least, so the periodic neighbours of a bin are distinct bins.
  if (bins_x_ < 3)
    throw std::invalid_argument("channel too short for the neighbour search: L must be at least "
                                "three bins (of max(range, 4))");
  bins_y_ = std::max(1, static_cast<int>(std::floor(width / side)));
  bin_x_ = length / bins_x_;
  bin_y_ = width / bins_y_;
}

std::size_t CellList::bin_of(double x, double y) const {
  const int bx = std::min(bins_x_ - 1, static_cast<int>(x / bin_x_));
  const int by = std::clamp(static_cast<int>(std::floor(y / bin_y_)), 0, bins_y_ - 1);
  return static_cast<std::size_t>(by * bins_x_ + bx);
}

void CellList::build(std::span<const membrane::Vec2> nodes, std::size_t group) {
  const auto bins = static_cast<std::size_t>(bins_x_ * bins_y_);
  const std::size_t n = nodes.size();
  start_.assign(bins + 1, 0);
  bin_.resize(n);
  std::vector<double> wrapped(n);
  for (std::size_t k = 0; k < n; ++k) {
    double x = std::fmod(nodes[k].x, length_);
    if (x < 0) x += length_;
    if (x >= length_) x -= length_;  // fmod of a tiny negative can round up to L
    wrapped[k] = x;
    bin_[k] = bin_of(x, nodes[k].y);
    ++start_[bin_[k] + 1];
  }
  for (std::size_t b = 0; b < bins; ++b) start_[b + 1] += start_[b];
  order_.resize(n);
  x_.resize(n);
  y_.resize(n);
  group_.resize(n);
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t at = fill[bin_[k]]++;
    order_[at] = k;
    x_[at] = wrapped[k];
    y_[at] = nodes[k].y;
    group_[at] = group ? k / group : 0;
  }
  grouped_ = group > 0;
}

}  // namespace rbc::contact
