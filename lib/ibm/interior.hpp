#pragma once
// Which lattice nodes lie inside a membrane: an even-odd scanline fill along the rows through
// the node centres y_j = j + 1/2. Each edge deposits its crossings into the rows it spans, each
// row's crossings are sorted and the nodes between pairs are inside. Cost: O(N + rows +
// nodes inside), the cell's bounding box, never the domain. A node exactly on an edge counts as
// inside on the edge's left in x and below its top in y (half-open rules), so two cells that
// share an edge never both claim a node.
#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "ibm/stencil.hpp"
#include "membrane/vec2.hpp"

namespace rbc::ibm {

/// Calls run(y, x_begin, x_end) for every run of inside nodes [x_begin, x_end) of row y, x
/// wrapped into [0, nx) (a run across the periodic edge comes as two).
template <class Run>
void for_each_inside_run(std::span<const membrane::Vec2> nodes, const LatticeShape& lattice,
                         std::vector<std::vector<double>>& scratch, Run&& run);

/// Calls inside(x, y) for every lattice node (x wrapped into [0, nx), y in [0, ny)) inside the
/// closed polygon `nodes`. `scratch` holds the per-row crossings between calls.
template <class Inside>
void for_each_inside(std::span<const membrane::Vec2> nodes, const LatticeShape& lattice,
                     std::vector<std::vector<double>>& scratch, Inside&& inside);

/// Keeps a per-node relaxation-time field equal to tau_in inside any cell and tau_out outside,
/// touching only the nodes that were or are inside.
class InteriorMap {
 public:
  InteriorMap(const LatticeShape& lattice, double tau_in, double tau_out)
      : lattice_(lattice), tau_in_(tau_in), tau_out_(tau_out) {}

  /// Resets the previous interior to tau_out, then marks the interiors of `cells`.
  template <class Cells>  // range of spans of Vec2
  void update(const Cells& cells, std::span<double> tau) {
    for (const auto& [first, end] : runs_)
      std::fill(tau.begin() + static_cast<std::ptrdiff_t>(first),
                tau.begin() + static_cast<std::ptrdiff_t>(end), tau_out_);
    runs_.clear();
    for (const auto& cell : cells)
      for_each_inside_run(std::span<const membrane::Vec2>(cell), lattice_, scratch_,
                          [&](int y, int x_begin, int x_end) {
                            const std::size_t first = lattice_.index(x_begin, y);
                            const std::size_t end = first + static_cast<std::size_t>(x_end - x_begin);
                            std::fill(tau.begin() + static_cast<std::ptrdiff_t>(first),
                                      tau.begin() + static_cast<std::ptrdiff_t>(end), tau_in_);
                            runs_.push_back({first, end});
                          });
  }
  /// Runs [first, end) of field indices marked inside.
  std::span<const std::pair<std::size_t, std::size_t>> inside() const { return runs_; }
  std::size_t count() const {
    std::size_t n = 0;
    for (const auto& [first, end] : runs_) n += end - first;
    return n;
  }

 private:
  LatticeShape lattice_;
  double tau_in_, tau_out_;
  std::vector<std::pair<std::size_t, std::size_t>> runs_;
  std::vector<std::vector<double>> scratch_;
};

}  // namespace rbc::ibm

#include "ibm/interior_impl.hpp"
