#include "contact/adhesion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rbc::contact {

namespace {
using membrane::Vec2;

// Two Vec2 (x0, y0, x1, y1) in one 256-bit vector (GCC's vector extension: AVX where the
// machine has it, pairs of SSE registers or scalars elsewhere).
using V4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));

// Vec2 is trivially copyable: its bytes are two doubles.
V4 load(const Vec2* p) {
  V4 v;
  std::memcpy(&v, static_cast<const void*>(p), sizeof v);
  return v;
}
void store(Vec2* p, V4 v) { std::memcpy(static_cast<void*>(p), &v, sizeof v); }

// clang spells the shuffles otherwise (checked with clang 14: unit_contact passes with this
// file compiled by it, the rest by GCC).
#if defined(__clang__)
#define RBC_SHUFFLE2(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#define RBC_SHUFFLE1(a, ...) __builtin_shufflevector(a, a, __VA_ARGS__)
#else
#define RBC_SHUFFLE2(a, b, ...) __builtin_shuffle(a, b, Mask4{__VA_ARGS__})
#define RBC_SHUFFLE1(a, ...) __builtin_shuffle(a, Mask4{__VA_ARGS__})
#endif
}  // namespace

// Each run (node i, partners j ... j + count - 1) is taken four partners at a time, in blocks
// that start at an even node: two vectors of two Vec2 each for positions and forces. Blocks of
// the next run (node i + 1, about the same partners) then hit the same addresses, whose
// stores the processor forwards to the loads; shifted by one node they would overlap half a
// vector and stall until the store retires. Lanes outside the run get zero force (they are
// still read and written back unchanged, so a block must lie inside the arrays: the last
// nodes are done one by one). Beyond the range force_over_r is zero by itself.
void add_pair_forces(const PairPotential& u, const PairList& pairs,
                     std::span<const membrane::Vec2> nodes, std::span<membrane::Vec2> forces) {
  // A copy: through the reference, every store to a force could change the potential as far
  // as the compiler knows.
  const PairPotential pot = u;
  const std::size_t n = nodes.size();
  const V4 zero = {};
  for (const PairList::Run& r : pairs.runs()) {
    const double xi = nodes[r.i].x + r.shift, yi = nodes[r.i].y;
    const V4 ri = {xi, yi, xi, yi};
    const std::size_t first = r.j, end = first + r.count;
    V4 on_i = zero;
    std::size_t b = first & ~std::size_t{1};
    for (; b < end && b + 4 <= n; b += 4) {
      const V4 da = ri - load(&nodes[b]), db = ri - load(&nodes[b + 2]);
      const V4 sa = da * da, sb = db * db;
      // r^2 of partners b, b + 2, b + 1, b + 3 (one division for four pairs).
      const V4 r2 = RBC_SHUFFLE2(sa, sb, 0, 4, 2, 6) + RBC_SHUFFLE2(sa, sb, 1, 5, 3, 7);
      const Mask4 node = Mask4{0, 2, 1, 3} + static_cast<std::int64_t>(b);
      const Mask4 inside =
          (node >= static_cast<std::int64_t>(first)) & (node < static_cast<std::int64_t>(end));
      const V4 g = inside ? pot.force_over_r(r2) : zero;
      const V4 fa = RBC_SHUFFLE1(g, 0, 0, 2, 2) * da, fb = RBC_SHUFFLE1(g, 1, 1, 3, 3) * db;
      store(&forces[b], load(&forces[b]) - fa);
      store(&forces[b + 2], load(&forces[b + 2]) - fb);
      on_i += fa + fb;
    }
    Vec2 f_i{on_i[0] + on_i[2], on_i[1] + on_i[3]};
    for (std::size_t k = std::max(b, first); k < end; ++k) {  // the arrays' last nodes
      const Vec2 d = Vec2{xi, yi} - nodes[k];
      const Vec2 f = pot.force_over_r(d.x * d.x + d.y * d.y) * d;
      forces[k] -= f;
      f_i += f;
    }
    forces[r.i] += f_i;
  }
}

double pair_energy(const PairPotential& u, const PairList& pairs,
                   std::span<const membrane::Vec2> nodes) {
  double energy = 0.0;
  pairs.for_each_pair(nodes, [&](std::size_t, std::size_t, membrane::Vec2 d) {
    energy += u.energy(std::sqrt(d.x * d.x + d.y * d.y));
  });
  return energy;
}

}  // namespace rbc::contact
