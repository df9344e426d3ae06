#pragma once
// The membranes of all cells: equal node counts, stored cell after cell in one array, each
// counter-clockwise and unwrapped (continuous across the periodic edge).
#include <cstddef>
#include <span>
#include <vector>

#include "membrane/vec2.hpp"

namespace rbc::suspension {

class Cells {
 public:
  Cells() = default;
  Cells(int nodes_per_cell, std::vector<membrane::Vec2> nodes);  // nodes.size() % N == 0

  std::size_t count() const { return count_; }
  std::size_t nodes_per_cell() const { return per_cell_; }
  std::span<membrane::Vec2> cell(std::size_t c) { return {nodes_.data() + c * per_cell_, per_cell_}; }
  std::span<const membrane::Vec2> cell(std::size_t c) const {
    return {nodes_.data() + c * per_cell_, per_cell_};
  }
  std::span<membrane::Vec2> nodes() { return nodes_; }
  std::span<const membrane::Vec2> nodes() const { return nodes_; }

  /// Every cell as a span, for InteriorMap::update and other per-cell loops.
  std::vector<std::span<const membrane::Vec2>> spans() const;

 private:
  std::size_t per_cell_ = 0;
  std::size_t count_ = 0;
  std::vector<membrane::Vec2> nodes_;
};

}  // namespace rbc::suspension
