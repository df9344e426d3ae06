#include "ibm/stencil.hpp"

#include <cmath>

namespace rbc::ibm {

Stencil make_stencil(Kernel k, membrane::Vec2 p, const LatticeShape& lattice) {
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

}  // namespace rbc::ibm
