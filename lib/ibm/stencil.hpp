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

/// Separable: node (a, b) of the stencil is at field index row[b] + column[a] with weight
/// wx[a] wy[b].
struct Stencil {
  static constexpr int max_width = 4;
  std::array<std::size_t, max_width> column{};  ///< x + 1 (wrapped)
  std::array<std::size_t, max_width> row{};     ///< (y + 1)(nx + 2) (clamped; weight 0 past a wall)
  std::array<double, max_width> wx{};
  std::array<double, max_width> wy{};
  int width = 0;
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
  for (std::size_t b = 0; b < static_cast<std::size_t>(s.width); ++b) {
    const double fx = s.wy[b] * f.x, fy = s.wy[b] * f.y;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = s.row[b] + s.column[a];
      field.x[n] += s.wx[a] * fx;
      field.y[n] += s.wx[a] * fy;
    }
  }
}

inline membrane::Vec2 interpolate(const Stencil& s, ConstFieldRef field) {
  membrane::Vec2 u;
  for (std::size_t b = 0; b < static_cast<std::size_t>(s.width); ++b) {
    double ux = 0.0, uy = 0.0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = s.row[b] + s.column[a];
      ux += s.wx[a] * field.x[n];
      uy += s.wx[a] * field.y[n];
    }
    u.x += s.wy[b] * ux;
    u.y += s.wy[b] * uy;
  }
  return u;
}

}  // namespace rbc::ibm
