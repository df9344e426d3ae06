#pragma once
// Which lattice nodes lie inside a membrane: an even-odd scanline fill along the rows through
// the node centres y_j = j + 1/2. Each edge deposits its crossings into the rows it spans, each
// row's crossings are sorted and the nodes between pairs are inside. Cost: O(N + rows +
// nodes inside), the cell's bounding box, never the domain. A node exactly on an edge counts as
// inside on the edge's left in x and below its top in y (half-open rules), so two cells that
// share an edge never both claim a node.
#include <span>
#include <vector>

#include "ibm/stencil.hpp"
#include "membrane/vec2.hpp"

namespace rbc::ibm {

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
    for (const std::size_t n : inside_) tau[n] = tau_out_;
    inside_.clear();
    for (const auto& cell : cells)
      for_each_inside(std::span<const membrane::Vec2>(cell), lattice_, scratch_, [&](int x, int y) {
        const std::size_t n = lattice_.index(x, y);
        tau[n] = tau_in_;
        inside_.push_back(n);
      });
  }
  std::span<const std::size_t> inside() const { return inside_; }

 private:
  LatticeShape lattice_;
  double tau_in_, tau_out_;
  std::vector<std::size_t> inside_;
  std::vector<std::vector<double>> scratch_;
};

}  // namespace rbc::ibm

#include "ibm/interior_impl.hpp"
