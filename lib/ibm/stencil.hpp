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
#include <cmath>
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
  bool contiguous = false;  ///< columns column[0], column[0] + 1, ... (no periodic wrap)
};

/// Inline, so that the stencil is built in place (returned through the stack, a 100-byte
/// struct costs a store-forwarding stall per node).
inline Stencil make_stencil(Kernel k, membrane::Vec2 p, const LatticeShape& lattice) {
  Stencil s;
  s.width = width(k);
  const double half = 0.5 * s.width;
  // First node whose distance to p is below the support: j + 1/2 > p - w/2.
  const int x0 = static_cast<int>(std::floor(p.x - 0.5 - half)) + 1;
  const int y0 = static_cast<int>(std::floor(p.y - 0.5 - half)) + 1;
  if (k == Kernel::peskin4) {  // the default: one square root per direction
    peskin4_weights(p.x - 0.5 - (x0 + 1), s.wx.data());
    peskin4_weights(p.y - 0.5 - (y0 + 1), s.wy.data());
  } else {
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const int offset = static_cast<int>(a);
      s.wx[a] = weight(k, x0 + offset + 0.5 - p.x);
      s.wy[a] = weight(k, y0 + offset + 0.5 - p.y);
    }
  }
  int column = x0 % lattice.nx;
  if (column < 0) column += lattice.nx;
  s.contiguous = column + s.width <= lattice.nx;
  const auto stride = static_cast<std::size_t>(lattice.nx + 2);
  for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
    const int offset = static_cast<int>(a);
    s.column[a] = static_cast<std::size_t>(column + 1);
    if (++column == lattice.nx) column = 0;
    const int j = y0 + offset;
    const bool fluid = j >= 0 && j < lattice.ny;
    if (!fluid) s.wy[a] = 0.0;
    s.row[a] = static_cast<std::size_t>((fluid ? j : (j < 0 ? 0 : lattice.ny - 1)) + 1) * stride;
  }
  return s;
}


struct FieldRef {
  double* x;
  double* y;
};
struct ConstFieldRef {
  const double* x;
  const double* y;
};

namespace detail {
// Fixed width and contiguous columns: each row is one short vector read-modify-write.
template <int W>
inline void spread_rows(const Stencil& s, membrane::Vec2 f, FieldRef field) {
  for (std::size_t b = 0; b < W; ++b) {
    double* px = field.x + s.row[b] + s.column[0];
    double* py = field.y + s.row[b] + s.column[0];
    const double gx = s.wy[b] * f.x, gy = s.wy[b] * f.y;
#pragma omp simd
    for (std::size_t a = 0; a < W; ++a) {
      px[a] += s.wx[a] * gx;
      py[a] += s.wx[a] * gy;
    }
  }
}

template <int W>
inline membrane::Vec2 interpolate_rows(const Stencil& s, ConstFieldRef field) {
  double ux = 0.0, uy = 0.0;
  for (std::size_t b = 0; b < W; ++b) {
    const double* px = field.x + s.row[b] + s.column[0];
    const double* py = field.y + s.row[b] + s.column[0];
    double rx = 0.0, ry = 0.0;
#pragma omp simd reduction(+ : rx, ry)
    for (std::size_t a = 0; a < W; ++a) {
      rx += s.wx[a] * px[a];
      ry += s.wx[a] * py[a];
    }
    ux += s.wy[b] * rx;
    uy += s.wy[b] * ry;
  }
  return {ux, uy};
}
}  // namespace detail

inline void spread(const Stencil& s, membrane::Vec2 f, FieldRef field) {
  if (s.contiguous && s.width == 4) return detail::spread_rows<4>(s, f, field);
  for (std::size_t b = 0; b < static_cast<std::size_t>(s.width); ++b) {
    const double fx = s.wy[b] * f.x, fy = s.wy[b] * f.y;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = s.row[b] + s.column[a];
      field.x[n] += s.wx[a] * fx;
      field.y[n] += s.wx[a] * fy;
    }
  }
}

/// Spreads only the stencil's rows whose field index lies in [first, end): a thread owning a band
/// of rows spreads a node that straddles its edge without touching the neighbour's rows.
inline void spread_rows_within(const Stencil& s, membrane::Vec2 f, FieldRef field,
                               std::size_t first, std::size_t end) {
  for (std::size_t b = 0; b < static_cast<std::size_t>(s.width); ++b) {
    if (s.row[b] < first || s.row[b] >= end) continue;
    const double fx = s.wy[b] * f.x, fy = s.wy[b] * f.y;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = s.row[b] + s.column[a];
      field.x[n] += s.wx[a] * fx;
      field.y[n] += s.wx[a] * fy;
    }
  }
}

inline membrane::Vec2 interpolate(const Stencil& s, ConstFieldRef field) {
  if (s.contiguous && s.width == 4) return detail::interpolate_rows<4>(s, field);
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
