#include "contact/cell_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace rbc::contact {

CellList::CellList(double length, double width, double range)
    : length_(length), width_(width), range2_(range * range) {
  if (!(range > 0) || !(length > 0) || !(width > 0))
    throw std::invalid_argument("cell list needs a positive range and channel size");
  bins_x_ = static_cast<int>(std::floor(length / range));
  // Three bins at least, so the periodic neighbours of a bin are distinct bins.
  if (bins_x_ < 3)
    throw std::invalid_argument("channel too short for the neighbour search: L must be at least "
                                "three interaction ranges");
  bins_y_ = std::max(1, static_cast<int>(std::floor(width / range)));
  bin_x_ = length / bins_x_;
  bin_y_ = width / bins_y_;
}

std::size_t CellList::bin_of(membrane::Vec2 r) const {
  double x = std::fmod(r.x, length_);
  if (x < 0) x += length_;
  const int bx = std::min(bins_x_ - 1, static_cast<int>(x / bin_x_));
  const int by = std::clamp(static_cast<int>(std::floor(r.y / bin_y_)), 0, bins_y_ - 1);
  return static_cast<std::size_t>(by * bins_x_ + bx);
}

void CellList::build(std::span<const membrane::Vec2> nodes) {
  const auto bins = static_cast<std::size_t>(bins_x_ * bins_y_);
  start_.assign(bins + 1, 0);
  bin_.resize(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    bin_[k] = bin_of(nodes[k]);
    ++start_[bin_[k] + 1];
  }
  for (std::size_t b = 0; b < bins; ++b) start_[b + 1] += start_[b];
  order_.resize(nodes.size());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < nodes.size(); ++k) order_[fill[bin_[k]]++] = k;
}

}  // namespace rbc::contact
