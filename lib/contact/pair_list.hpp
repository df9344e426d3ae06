#pragma once
// Verlet list of node pairs of different cells: the pairs closer than range + skin, found with
// the cell list, kept until some node has moved more than skin/2 since the build. Until then no
// pair can have come from beyond range + skin to within range (each node moved at most skin/2),
// so the list is exact, not an approximation; at the flow speeds of a Stokesian suspension
// (~0.01 lattice units per step) it is rebuilt every few tens of steps instead of every step.
// Each pair keeps the periodic image it was found in (a multiple of L added to x_i - x_j):
// positions are unwrapped and move continuously, so the image stays right while |d| << L/2.
// The pairs are stored as runs: node i with nodes j, j+1, ..., j+count-1 (of other cells), all in
// the same image. Near a membrane the partners of a node are a stretch of consecutive nodes
// of the facing membrane (5.8 on average in the dense benchmark's state), so a run's partners are contiguous
// in memory and the force loop over them vectorises (contact/adhesion.cpp).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "contact/cell_list.hpp"
#include "membrane/vec2.hpp"

namespace rbc::contact {

class PairList {
 public:
  /// Channel [0, length) x [0, width), periodic in x; range > 0, skin >= 0.
  PairList(double length, double width, double range, double skin);

  /// Rebuilds the list if this is the first call, the number of nodes changed, or a node moved
  /// more than skin/2 since the last build; `group` as in CellList::build (nodes per cell).
  /// Returns whether it rebuilt.
  bool update(std::span<const membrane::Vec2> nodes, std::size_t group);

  /// Node i and nodes j ... j + count - 1 (i < j, of other cells than i's, count >= 1):
  /// d.x = x_i - x_k + shift for each of them.
  struct Run {
    std::uint32_t i, j, count;
    double shift;
  };

  /// Calls pair(i, j, d) for every listed pair closer than the range, d = r_i - r_j (minimum
  /// image), in the fixed order of the last build (by i, then j: reproducible sums). `nodes`
  /// are the positions of the last update.
  template <class Pair>
  void for_each_pair(std::span<const membrane::Vec2> nodes, Pair&& pair) const {
    for (const Run& r : runs_)
      for (std::uint32_t j = r.j; j < r.j + r.count; ++j) {
        const membrane::Vec2 d{nodes[r.i].x - nodes[j].x + r.shift, nodes[r.i].y - nodes[j].y};
        if (d.x * d.x + d.y * d.y < range2_) pair(std::size_t{r.i}, std::size_t{j}, d);
      }
  }

  /// The listed pairs as runs, in the order of for_each_pair.
  std::span<const Run> runs() const { return runs_; }
  std::size_t size() const { return size_; }           ///< pairs within range + skin
  std::size_t builds() const { return builds_; }       ///< rebuilds so far
  /// Positions at the last build (empty before the first).
  std::span<const membrane::Vec2> reference() const { return reference_; }
  /// The list as it was after `builds` builds, the last at positions `reference` (restarts:
  /// the same pairs in the same order, so sums over them repeat bit for bit).
  void restore(std::span<const membrane::Vec2> reference, std::size_t group, std::size_t builds);

 private:
  void build(std::span<const membrane::Vec2> nodes, std::size_t group);

  struct Entry {
    std::uint32_t i, j;
    double shift;  ///< d.x = x_i - x_j + shift
  };
  CellList cells_;
  double length_, range2_, half_skin2_;
  std::vector<Entry> found_;  ///< the pairs of a build before they are sorted into runs
  std::vector<Run> runs_;
  std::size_t size_ = 0;
  std::vector<membrane::Vec2> reference_;  ///< positions at the last build
  std::size_t builds_ = 0;
};

}  // namespace rbc::contact
