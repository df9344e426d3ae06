#include "ibm/stencil.hpp"

#include <algorithm>
#include <stdexcept>

namespace rbc::ibm {

void make_stencils(Kernel k, std::span<const membrane::Vec2> nodes, const LatticeShape& lattice,
                   std::span<Stencil> out) {
  if (out.size() != nodes.size()) throw std::invalid_argument("make_stencils: sizes differ");
  if (k != Kernel::peskin4) {
    for (std::size_t n = 0; n < nodes.size(); ++n) out[n] = make_stencil(k, nodes[n], lattice);
    return;
  }
  // As make_stencil, with the floors and square roots of a block of nodes in one loop.
  constexpr std::size_t block = 32;
  alignas(64) double x0[block], y0[block], tx[block], ty[block], qx[block], qy[block];
  const double nx = lattice.nx, inv_nx = 1.0 / nx;
  for (std::size_t start = 0; start < nodes.size(); start += block) {
    const std::size_t m = std::min(block, nodes.size() - start);
    const membrane::Vec2* p = nodes.data() + start;
#pragma omp simd
    for (std::size_t i = 0; i < m; ++i) {
      const double sx = p[i].x - 1.5, sy = p[i].y - 1.5;
      x0[i] = std::floor(sx);
      y0[i] = std::floor(sy);
      tx[i] = sx - x0[i];
      ty[i] = sy - y0[i];
      qx[i] = peskin4_root(tx[i]);
      qy[i] = peskin4_root(ty[i]);
      // The first column wrapped into [0, nx). Exact on integers, except that x0 * (1/nx)
      // may round to just below an integer m when x0 = m nx (nx = 49, 98, ...), giving nx.
      const double c = x0[i] - nx * std::floor(x0[i] * inv_nx);
      x0[i] = c >= nx ? c - nx : c;
    }
    for (std::size_t i = 0; i < m; ++i) {
      Stencil& s = out[start + i];
      s.width = 4;
      peskin4_weights(tx[i], qx[i], s.wx.data());
      peskin4_weights(ty[i], qy[i], s.wy.data());
      detail::finish(s, static_cast<int>(x0[i]), static_cast<int>(y0[i]), lattice);
    }
  }
}

void spread(std::span<const Stencil> stencils, std::span<const membrane::Vec2> forces,
            FieldRef field, int row_begin, int row_end) {
  if (forces.size() != stencils.size()) throw std::invalid_argument("spread: sizes differ");
  // Successive nodes of a membrane add into overlapping field entries, so in storage order
  // each read-modify-write waits for the previous node's store to the same rows (a chain of
  // store-to-load forwarding through memory). Taking node k of each third of the nodes in turn
  // (other cells, other field entries) runs three such chains side by side (measured in
  // docs/performance.md). The order is fixed by the node count alone,
  // so every field entry is still summed in the same order at any thread count.
  constexpr std::size_t streams = 3;
  const std::size_t n = stencils.size(), third = n / streams;
  for (std::size_t k = 0; k < third; ++k)
    for (std::size_t s = 0; s < streams; ++s) {
      const std::size_t m = s * third + k;
      spread_rows(stencils[m], forces[m], field, row_begin, row_end);
    }
  for (std::size_t m = streams * third; m < n; ++m)
    spread_rows(stencils[m], forces[m], field, row_begin, row_end);
}

void interpolate(std::span<const Stencil> stencils, ConstFieldRef field,
                 std::span<membrane::Vec2> out) {
  if (out.size() != stencils.size()) throw std::invalid_argument("interpolate: sizes differ");
  for (std::size_t k = 0; k < stencils.size(); ++k) out[k] = interpolate(stencils[k], field);
}

}  // namespace rbc::ibm
