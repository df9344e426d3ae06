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

  /// Bins the nodes (positions may be unwrapped in x and stray slightly past the walls). With
  /// `group` > 0, nodes k / group form a group (a cell) and pairs within a group are skipped.
  /// The list keeps its own copy of the positions, wrapped into [0, L) and in bin order, so the
  /// search runs over contiguous memory.
  void build(std::span<const membrane::Vec2> nodes, std::size_t group = 0);

  /// Calls pair(i, j, d) once for every pair i < j of nodes (of different groups) closer than
  /// the range, d = r_i - r_j with the minimum-image convention in x, for the nodes of the last
  /// build. Pairs come in an order fixed by the bins, so pair sums are reproducible.
  template <class Pair>
  void for_each_pair(Pair&& pair) const;

 private:
  std::size_t bin_of(double x, double y) const;

  double length_, width_, range2_;
  int bins_x_, bins_y_;
  double bin_x_, bin_y_;
  std::vector<std::size_t> start_;  ///< first entry of each bin in order_ (bins + 1)
  std::vector<std::size_t> order_;  ///< node indices sorted by bin
  std::vector<std::size_t> bin_;    ///< bin of each node
  std::vector<double> x_, y_;       ///< positions in bin order, x wrapped into [0, L)
  std::vector<std::size_t> group_;  ///< group of each entry in bin order
  bool grouped_ = false;
};

}  // namespace rbc::contact

#include "contact/cell_list_impl.hpp"
