#include "fluid/collide_stream.hpp"

#include <array>

namespace rbc::fluid {
namespace {

using d2q9::Q;
// One population of each opposite pair (1-3, 2-4, 5-7, 6-8).
constexpr std::array<std::size_t, 4> pair_heads{1, 2, 5, 6};

// One population pair (i, opposite(i)) of the TRT collision, or a single BGK population.
// Guo's forcing term w_i [3 (c_i - u).F + 9 (c_i.u)(c_i.F)] is split the same way as the
// populations: its symmetric part relaxes with omega+, its antisymmetric part with omega-
// (Ginzburg, Commun. Comput. Phys. 3, 2008; Krueger et al. 2017, sec. 10.7).

template <Collision C, bool HasForce, bool HasTau>
void rows(const Populations& src, Populations& dst, const FluidConfig& config,
          const NodeFields& fields, int y_begin, int y_end) {
  const int nx = src.nx();
  const double uniform_omega = 1.0 / config.tau;
  const double gx = config.force_x;
  const double gy = config.force_y;

  for (int y = y_begin; y < y_end; ++y) {
    const std::size_t row = src.index(0, y);
    std::array<const double*, Q> in{};
    std::array<double*, Q> out{};
    for (std::size_t i = 0; i < Q; ++i) {
      in[i] = src.data(i) + static_cast<std::ptrdiff_t>(row) + src.upstream_offset(i);
      out[i] = dst.data(i) + row;
    }
    const double* fx_node = HasForce ? fields.force_x + row : nullptr;
    const double* fy_node = HasForce ? fields.force_y + row : nullptr;
    const double* tau_node = HasTau ? fields.tau + row : nullptr;
    double* ux_node = HasForce ? fields.velocity_x + row : nullptr;
    double* uy_node = HasForce ? fields.velocity_y + row : nullptr;

#pragma omp simd
    for (int x = 0; x < nx; ++x) {
      double f[Q];
#pragma GCC unroll 9
      for (std::size_t i = 0; i < Q; ++i) f[i] = in[i][x];

      double fx = gx;
      double fy = gy;
      if constexpr (HasForce) {
        fx += fx_node[x];
        fy += fy_node[x];
      }
      const double rho = f[0] + f[1] + f[2] + f[3] + f[4] + f[5] + f[6] + f[7] + f[8];
      const double inv_rho = 1.0 / rho;
      // Velocity with the half-force correction (Guo, Zheng, Shi, PRE 65, 046308, 2002).
      const double ux = (f[1] - f[3] + f[5] - f[6] - f[7] + f[8] + 0.5 * fx) * inv_rho;
      const double uy = (f[2] - f[4] + f[5] + f[6] - f[7] - f[8] + 0.5 * fy) * inv_rho;
      if constexpr (HasForce) {
        ux_node[x] = ux;
        uy_node[x] = uy;
      }
      const double uu = ux * ux + uy * uy;
      const double uf = ux * fx + uy * fy;
      const double omega = HasTau ? 1.0 / tau_node[x] : uniform_omega;

      if constexpr (C == Collision::bgk) {
        const double keep = 1.0 - omega;
        const double source = 1.0 - 0.5 * omega;
        out[0][x] = keep * f[0] + omega * d2q9::w[0] * rho * (1.0 - 1.5 * uu) -
                    source * d2q9::w[0] * 3.0 * uf;
        // Pairs as in TRT below: the equilibrium and the forcing split into parts even and odd
        // in c_i, computed once for i and o = opposite(i).
#pragma GCC unroll 4
        for (const std::size_t i : pair_heads) {
          const std::size_t o = d2q9::opposite[i];
          const double cu = d2q9::cx[i] * ux + d2q9::cy[i] * uy;
          const double cf = d2q9::cx[i] * fx + d2q9::cy[i] * fy;
          const double even = omega * d2q9::w[i] * rho * (1.0 + 4.5 * cu * cu - 1.5 * uu) +
                              source * d2q9::w[i] * (9.0 * cu * cf - 3.0 * uf);
          const double odd = omega * d2q9::w[i] * rho * 3.0 * cu + source * d2q9::w[i] * 3.0 * cf;
          out[i][x] = keep * f[i] + even + odd;
          out[o][x] = keep * f[o] + even - odd;
        }
      } else {
        // omega- from the magic parameter: (1/omega+ - 1/2)(1/omega- - 1/2) = Lambda.
        const double omega_minus = 1.0 / (trt_magic / (1.0 / omega - 0.5) + 0.5);
        const double source_plus = 1.0 - 0.5 * omega;
        const double source_minus = 1.0 - 0.5 * omega_minus;
        // The rest population has no odd part.
        out[0][x] = f[0] - omega * (f[0] - d2q9::w[0] * rho * (1.0 - 1.5 * uu)) -
                    source_plus * d2q9::w[0] * 3.0 * uf;
        // Each pair (i, o = opposite(i)) once: the even parts (equilibrium, forcing) are the
        // same for i and o, the odd parts change sign, so out_i = f_i + even + odd and
        // out_o = f_o + even - odd.
#pragma GCC unroll 4
        for (const std::size_t i : pair_heads) {
          const std::size_t o = d2q9::opposite[i];
          const double cu = d2q9::cx[i] * ux + d2q9::cy[i] * uy;
          const double cf = d2q9::cx[i] * fx + d2q9::cy[i] * fy;
          const double feq_plus = d2q9::w[i] * rho * (1.0 + 4.5 * cu * cu - 1.5 * uu);
          const double feq_minus = d2q9::w[i] * rho * 3.0 * cu;
          const double guo_plus = d2q9::w[i] * (9.0 * cu * cf - 3.0 * uf);
          const double guo_minus = d2q9::w[i] * 3.0 * cf;
          const double even = source_plus * guo_plus - omega * (0.5 * (f[i] + f[o]) - feq_plus);
          const double odd = source_minus * guo_minus - omega_minus * (0.5 * (f[i] - f[o]) - feq_minus);
          out[i][x] = f[i] + even + odd;
          out[o][x] = f[o] + even - odd;
        }
      }
    }
  }
}

using RowsFn = void (*)(const Populations&, Populations&, const FluidConfig&, const NodeFields&,
                        int, int);

template <Collision C>
RowsFn select(bool has_force, bool has_tau) {
  if (has_force) return has_tau ? rows<C, true, true> : rows<C, true, false>;
  return has_tau ? rows<C, false, true> : rows<C, false, false>;
}

}  // namespace

void collide_stream(const Populations& src, Populations& dst, const FluidConfig& config,
                    const NodeFields& fields, int y_begin, int y_end) {
  const bool has_force = fields.force_x != nullptr;
  const bool has_tau = fields.tau != nullptr;
  const RowsFn fn = config.collision == Collision::bgk ? select<Collision::bgk>(has_force, has_tau)
                                                       : select<Collision::trt>(has_force, has_tau);
  fn(src, dst, config, fields, y_begin, y_end);
}

}  // namespace rbc::fluid
