#pragma once
// Storage of the nine populations on an nx x ny lattice, structure-of-arrays, with one ghost
// layer all around. Ghosts hold what a node pulls from across a periodic edge or a wall, so the
// collide-stream kernel has no branches: every fluid node pulls f_i from x - c_i unconditionally.
// What is stored is the deviation f_i - w_i from the equilibrium at rest (rho = 1, u = 0): in
// these flows it is O(1e-3) of f_i, so a single-precision build (cmake -DRBC_FLOAT=ON) keeps
// about seven significant digits of what changes instead of losing three of them to w_i
// (Lehmann et al., Phys. Rev. E 106, 015308, 2022; Skordos, Phys. Rev. E 48, 4823, 1993).
// at()/set()/pulled() speak full populations in double; data() gives the stored deviations.
#include <cstddef>
#include <vector>

#include "lattice/d2q9.hpp"

namespace rbc::fluid {

#ifdef RBC_FLOAT_POPULATIONS
using Stored = float;
#else
using Stored = double;
#endif

class Populations {
 public:
  Populations(int nx, int ny);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// Distance in memory between rows (nx + 2 ghosts).
  std::ptrdiff_t stride() const { return stride_; }
  /// Number of stored nodes per population, ghosts included.
  std::size_t size() const { return size_; }
  /// Memory index of node (x, y), x in [-1, nx], y in [-1, ny].
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>((y + 1) * stride_ + (x + 1));
  }
  /// Memory offset of the upstream node x - c_i.
  std::ptrdiff_t upstream_offset(std::size_t i) const {
    return -(d2q9::cx[i] + d2q9::cy[i] * stride_);
  }

  /// The stored deviations f_i - w_i of population i.
  Stored* data(std::size_t i) { return values_.data() + i * size_; }
  const Stored* data(std::size_t i) const { return values_.data() + i * size_; }
  /// The stored deviation at (x, y) (copies between nodes need no shift).
  Stored& deviation(std::size_t i, int x, int y) { return values_[i * size_ + index(x, y)]; }
  /// Population f_i at (x, y).
  double at(std::size_t i, int x, int y) const {
    return d2q9::w[i] + static_cast<double>(values_[i * size_ + index(x, y)]);
  }
  void set(std::size_t i, int x, int y, double f) {
    values_[i * size_ + index(x, y)] = static_cast<Stored>(f - d2q9::w[i]);
  }
  /// f_i arriving at (x, y) by streaming: the stored (post-collision) value at x - c_i.
  double pulled(std::size_t i, int x, int y) const {
    return at(i, x - d2q9::cx[i], y - d2q9::cy[i]);
  }

 private:
  int nx_, ny_;
  std::ptrdiff_t stride_;
  std::size_t size_;
  std::vector<Stored> values_;
};

}  // namespace rbc::fluid
