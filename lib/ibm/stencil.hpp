#pragma once
// Where one membrane node meets the lattice: the kernel's nodes and weights around it. One
// stencil serves both spreading and interpolation, so the two are adjoint by construction:
//   spread:       F(x_ab) += w_a w_b f             interpolate:  U = sum_ab w_a w_b u(x_ab)
//   => sum_x F(x).u(x) = sum_nodes f.U exactly.
// Lattice node (i, j) sits at (i + 1/2, j + 1/2); columns wrap periodically; rows beyond a wall
// (j < 0 or j >= ny) get weight zero and a clamped index, so nothing is read or written past the
// walls. Wall repulsion (contact/wall_repulsion.hpp) keeps nodes far enough that this
// truncation rarely acts; where it does, it equals taking the fluid velocity beyond the wall as
// zero and dropping the force that would land there.
#include <array>
#include <cstddef>

#include "ibm/kernel.hpp"
#include "membrane/vec2.hpp"

namespace rbc::ibm {

/// The lattice a stencil maps onto, with the field layout of fluid::Populations.
struct LatticeShape {
  int nx = 0;
  int ny = 0;
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>((y + 1) * (nx + 2) + (x + 1));
  }
};

struct Stencil {
  static constexpr int max_width = 4;
  std::array<std::size_t, max_width * max_width> node{};  ///< field index, row-major (b, a)
  std::array<double, max_width * max_width> weight{};
  int size = 0;  ///< width^2 entries in use
};

Stencil make_stencil(Kernel k, membrane::Vec2 p, const LatticeShape& lattice);

struct FieldRef {
  double* x;
  double* y;
};
struct ConstFieldRef {
  const double* x;
  const double* y;
};

inline void spread(const Stencil& s, membrane::Vec2 f, FieldRef field) {
  for (int k = 0; k < s.size; ++k) {
    const std::size_t n = s.node[static_cast<std::size_t>(k)];
    const double w = s.weight[static_cast<std::size_t>(k)];
    field.x[n] += w * f.x;
    field.y[n] += w * f.y;
  }
}

inline membrane::Vec2 interpolate(const Stencil& s, ConstFieldRef field) {
  membrane::Vec2 u;
  for (int k = 0; k < s.size; ++k) {
    const std::size_t n = s.node[static_cast<std::size_t>(k)];
    const double w = s.weight[static_cast<std::size_t>(k)];
    u.x += w * field.x[n];
    u.y += w * field.y[n];
  }
  return u;
}

}  // namespace rbc::ibm
