#include "ibm/stencil.hpp"

#include <cmath>

namespace rbc::ibm {

Stencil make_stencil(Kernel k, membrane::Vec2 p, const LatticeShape& lattice) {
  const int w = width(k);
  const double half = 0.5 * w;
  // First node whose distance to p is below the support: j + 1/2 > p - w/2.
  const int x0 = static_cast<int>(std::floor(p.x - 0.5 - half)) + 1;
  const int y0 = static_cast<int>(std::floor(p.y - 0.5 - half)) + 1;
  std::array<double, Stencil::max_width> wx{}, wy{};
  std::array<int, Stencil::max_width> column{}, row{};
  for (int a = 0; a < w; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    wx[ua] = weight(k, x0 + a + 0.5 - p.x);
    column[ua] = ((x0 + a) % lattice.nx + lattice.nx) % lattice.nx;
    const int j = y0 + a;
    const bool fluid = j >= 0 && j < lattice.ny;
    wy[ua] = fluid ? weight(k, j + 0.5 - p.y) : 0.0;
    row[ua] = fluid ? j : (j < 0 ? 0 : lattice.ny - 1);
  }
  Stencil s;
  s.size = w * w;
  for (int b = 0; b < w; ++b)
    for (int a = 0; a < w; ++a) {
      const auto e = static_cast<std::size_t>(b * w + a);
      s.node[e] = lattice.index(column[static_cast<std::size_t>(a)], row[static_cast<std::size_t>(b)]);
      s.weight[e] = wx[static_cast<std::size_t>(a)] * wy[static_cast<std::size_t>(b)];
    }
  return s;
}

}  // namespace rbc::ibm
