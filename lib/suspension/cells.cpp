#include "suspension/cells.hpp"

#include <stdexcept>

namespace rbc::suspension {

Cells::Cells(int nodes_per_cell, std::vector<membrane::Vec2> nodes)
    : per_cell_(static_cast<std::size_t>(nodes_per_cell)), nodes_(std::move(nodes)) {
  if (nodes_per_cell < 3) throw std::invalid_argument("a cell needs at least 3 nodes");
  if (nodes_.size() % per_cell_ != 0)
    throw std::invalid_argument("node count is not a multiple of the nodes per cell");
  count_ = nodes_.size() / per_cell_;
}

std::vector<std::span<const membrane::Vec2>> Cells::spans() const {
  std::vector<std::span<const membrane::Vec2>> s;
  s.reserve(count_);
  for (std::size_t c = 0; c < count_; ++c) s.push_back(cell(c));
  return s;
}

}  // namespace rbc::suspension
