#pragma once
// Storage of the nine populations on an nx x ny lattice, structure-of-arrays, with one ghost
// layer all around. Ghosts hold what a node pulls from across a periodic edge or a wall, so the
// collide-stream kernel has no branches: every fluid node pulls f_i from x - c_i unconditionally.
#include <cstddef>
#include <vector>

#include "lattice/d2q9.hpp"

namespace rbc::fluid {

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

  double* data(std::size_t i) { return values_.data() + i * size_; }
  const double* data(std::size_t i) const { return values_.data() + i * size_; }
  double& at(std::size_t i, int x, int y) { return values_[i * size_ + index(x, y)]; }
  double at(std::size_t i, int x, int y) const { return values_[i * size_ + index(x, y)]; }
  /// f_i arriving at (x, y) by streaming: the stored (post-collision) value at x - c_i.
  double pulled(std::size_t i, int x, int y) const {
    return at(i, x - d2q9::cx[i], y - d2q9::cy[i]);
  }

  std::vector<double>& raw() { return values_; }
  const std::vector<double>& raw() const { return values_; }

 private:
  int nx_, ny_;
  std::ptrdiff_t stride_;
  std::size_t size_;
  std::vector<double> values_;
};

}  // namespace rbc::fluid
