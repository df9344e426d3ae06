#pragma once
// Where one membrane node meets the lattice: the kernel's nodes and weights around it. One
// stencil serves both spreading and interpolation, so the two are adjoint by construction:
//   spread:       F(x_ab) += w_a w_b f             interpolate:  U = sum_ab w_a w_b u(x_ab)
//   => sum_x F(x).u(x) = sum_nodes f.U exactly.
// Lattice node (i, j) sits at (i + 1/2, j + 1/2); columns wrap periodically; rows beyond a wall
// (j < 0 or j >= ny) are skipped, so nothing is read or written past the walls. Wall repulsion
// (contact/wall_repulsion.hpp) keeps nodes far enough that this truncation rarely acts; where
// it does, it equals taking the fluid velocity beyond the wall as zero and dropping the force
// that would land there.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "ibm/kernel.hpp"
#include "membrane/vec2.hpp"

namespace rbc::ibm {

/// The lattice a stencil maps onto, with the field layout of fluid::Populations (one ghost
/// layer around the nx x ny fluid nodes).
struct LatticeShape {
  int nx = 0;
  int ny = 0;
  std::size_t stride() const { return static_cast<std::size_t>(nx + 2); }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * stride() + static_cast<std::size_t>(x + 1);
  }
};

/// A two-component field on a lattice (forces to spread into, velocities to interpolate).
struct FieldRef {
  double* x;
  double* y;
  LatticeShape lattice;
};
struct ConstFieldRef {
  const double* x;
  const double* y;
  LatticeShape lattice;
};

/// Separable: node (a, b) of the stencil is column (column + a) mod nx, row row + b, with
/// weight wx[a] wy[b]. 88 bytes, so that the stencils of all membrane nodes stay in L2 from
/// spreading to interpolation.
struct Stencil {
  static constexpr int max_width = 4;
  std::array<double, max_width> wx{};
  std::array<double, max_width> wy{};
  std::int32_t column = 0;  ///< first column, wrapped into [0, nx)
  std::int32_t row = 0;     ///< first row; rows past a wall are skipped
  std::int32_t width = 0;
  /// Field index of node (column, row) when `simple`: width 4, no periodic wrap and every
  /// row in the fluid (the usual case, spread and interpolated as four 4-wide rows).
  std::uint32_t first = 0;
  bool simple = false;
};

namespace detail {
/// column: the first column, already wrapped into [0, nx).
inline void finish(Stencil& s, int column, int y0, const LatticeShape& lattice) {
  s.column = column;
  s.row = y0;
  s.simple = s.width == 4 && column + 4 <= lattice.nx && y0 >= 0 && y0 + 4 <= lattice.ny;
  s.first = s.simple ? static_cast<std::uint32_t>(lattice.index(column, y0)) : 0;
}
inline int wrap(int x, int nx) {
  const int c = x % nx;
  return c < 0 ? c + nx : c;
}
}  // namespace detail

/// One node's stencil (the reference the bulk `make_stencils` is tested against).
inline Stencil make_stencil(Kernel k, membrane::Vec2 p, const LatticeShape& lattice) {
  Stencil s;
  s.width = width(k);
  int x0 = 0, y0 = 0;
  if (k == Kernel::peskin4) {
    // Nodes x0 .. x0 + 3 with x0 = floor(p - 3/2); t = p - 3/2 - x0 in [0, 1) is the point's
    // place between nodes x0 + 1 and x0 + 2. One square root per direction.
    const double sx = p.x - 1.5, sy = p.y - 1.5;
    const double fx = std::floor(sx), fy = std::floor(sy);
    peskin4_weights(sx - fx, s.wx.data());
    peskin4_weights(sy - fy, s.wy.data());
    x0 = static_cast<int>(fx);
    y0 = static_cast<int>(fy);
  } else {
    // First node whose distance to p is below the support: j + 1/2 > p - w/2.
    const double half = 0.5 * s.width;
    x0 = static_cast<int>(std::floor(p.x - 0.5 - half)) + 1;
    y0 = static_cast<int>(std::floor(p.y - 0.5 - half)) + 1;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const int offset = static_cast<int>(a);
      s.wx[a] = weight(k, x0 + offset + 0.5 - p.x);
      s.wy[a] = weight(k, y0 + offset + 0.5 - p.y);
    }
  }
  detail::finish(s, detail::wrap(x0, lattice.nx), y0, lattice);
  return s;
}

/// The stencils of all `nodes` into `out` (same size). For the 4-point kernel the floors,
/// square roots and weights of a block of nodes are computed in one loop the compiler
/// vectorises (make_stencil one node at a time does not; docs/performance.md).
void make_stencils(Kernel k, std::span<const membrane::Vec2> nodes, const LatticeShape& lattice,
                   std::span<Stencil> out);

/// Spreads only the stencil's rows in [row_begin, row_end): a thread owning a band of rows
/// spreads a node that straddles its edge without touching the neighbour's rows.
// always_inline: left to itself GCC calls these from the bulk loops below, passing the field
// through the stack and returning the velocity through memory (a store-forwarding stall per
// node, a third of the interpolation's time).
[[gnu::always_inline]] inline void spread_rows(const Stencil& s, membrane::Vec2 f,
                                               FieldRef field, int row_begin, int row_end) {
  const LatticeShape& lattice = field.lattice;
  if (s.row >= row_end || s.row + s.width <= row_begin) return;
  if (s.simple && s.row >= row_begin && s.row + 4 <= row_end) {
    for (std::size_t b = 0; b < 4; ++b) {  // four short vector read-modify-writes
      double* px = field.x + s.first + b * lattice.stride();
      double* py = field.y + s.first + b * lattice.stride();
      const double gx = s.wy[b] * f.x, gy = s.wy[b] * f.y;
#pragma omp simd
      for (std::size_t a = 0; a < 4; ++a) {
        px[a] += s.wx[a] * gx;
        py[a] += s.wx[a] * gy;
      }
    }
    return;
  }
  for (int b = 0; b < s.width; ++b) {
    const int j = s.row + b;
    if (j < 0 || j >= lattice.ny || j < row_begin || j >= row_end) continue;
    const double gx = s.wy[static_cast<std::size_t>(b)] * f.x;
    const double gy = s.wy[static_cast<std::size_t>(b)] * f.y;
    int column = s.column;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = lattice.index(column, j);
      field.x[n] += s.wx[a] * gx;
      field.y[n] += s.wx[a] * gy;
      if (++column == lattice.nx) column = 0;
    }
  }
}

inline void spread(const Stencil& s, membrane::Vec2 f, FieldRef field) {
  spread_rows(s, f, field, 0, field.lattice.ny);
}

[[gnu::always_inline]] inline membrane::Vec2 interpolate(const Stencil& s, ConstFieldRef field) {
  const LatticeShape& lattice = field.lattice;
  double ux = 0.0, uy = 0.0;
  if (s.simple) {
    // Rows weighted by wy into one 4-wide column sum, then one dot product with wx: a single
    // horizontal reduction per component instead of one per row.
    std::array<double, 4> cx{}, cy{};
    for (std::size_t b = 0; b < 4; ++b) {
      const double* px = field.x + s.first + b * lattice.stride();
      const double* py = field.y + s.first + b * lattice.stride();
#pragma omp simd
      for (std::size_t a = 0; a < 4; ++a) {
        cx[a] += s.wy[b] * px[a];
        cy[a] += s.wy[b] * py[a];
      }
    }
#pragma omp simd reduction(+ : ux, uy)
    for (std::size_t a = 0; a < 4; ++a) {
      ux += s.wx[a] * cx[a];
      uy += s.wx[a] * cy[a];
    }
    return {ux, uy};
  }
  for (int b = 0; b < s.width; ++b) {
    const int j = s.row + b;
    if (j < 0 || j >= lattice.ny) continue;
    double rx = 0.0, ry = 0.0;
    int column = s.column;
    for (std::size_t a = 0; a < static_cast<std::size_t>(s.width); ++a) {
      const std::size_t n = lattice.index(column, j);
      rx += s.wx[a] * field.x[n];
      ry += s.wx[a] * field.y[n];
      if (++column == lattice.nx) column = 0;
    }
    ux += s.wy[static_cast<std::size_t>(b)] * rx;
    uy += s.wy[static_cast<std::size_t>(b)] * ry;
  }
  return {ux, uy};
}

/// All nodes at once (what the coupled step calls). spread: forces[k] with stencils[k], into
/// the rows [row_begin, row_end) only, visiting the nodes in an order fixed by their count
/// (three thirds interleaved), so each field entry's sum has one order at any thread count.
void spread(std::span<const Stencil> stencils, std::span<const membrane::Vec2> forces,
            FieldRef field, int row_begin, int row_end);
/// out[k] = the field interpolated with stencils[k].
void interpolate(std::span<const Stencil> stencils, ConstFieldRef field,
                 std::span<membrane::Vec2> out);

}  // namespace rbc::ibm
