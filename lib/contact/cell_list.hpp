#pragma once
// Neighbour search for node pairs closer than a range: nodes are binned into square bins of
// side >= range over the channel (periodic in x with period L, bounded in y), and only the
// eight neighbouring bins are searched. Building is a counting sort, O(nodes + bins); a search
// is O(nodes x neighbours per bin), linear in the number of nodes at fixed density.
#include <cstddef>
#include <span>
#include <vector>

#include "membrane/vec2.hpp"

namespace rbc::contact {

class CellList {
 public:
  /// Channel [0, length) x [0, width) with periodic x; range > 0.
  CellList(double length, double width, double range);

  /// Bins the nodes (positions may be unwrapped in x and stray slightly past the walls).
  void build(std::span<const membrane::Vec2> nodes);

  /// Calls pair(i, j, d) once for every pair i < j of nodes closer than the range, d = r_i -
  /// r_j with the minimum-image convention in x. Pairs come in an order fixed by the bins, so
  /// pair sums are reproducible; callers that need order-independent results sum per node.
  template <class Pair>
  void for_each_pair(std::span<const membrane::Vec2> nodes, Pair&& pair) const;

 private:
  std::size_t bin_of(membrane::Vec2 r) const;

  double length_, width_, range2_;
  int bins_x_, bins_y_;
  double bin_x_, bin_y_;
  std::vector<std::size_t> start_;  ///< first entry of each bin in order_ (bins + 1)
  std::vector<std::size_t> order_;  ///< node indices sorted by bin
  std::vector<std::size_t> bin_;    ///< bin of each node
};

}  // namespace rbc::contact

#include "contact/cell_list_impl.hpp"
