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
    std::array<const Stored*, Q> in{};
    std::array<Stored*, Q> out{};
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
      // Deviations d_i = f_i - w_i, as stored: the collision below is written in them (the
      // w_i cancel from the momentum, and from f - f_eq up to w_i (rho - 1)), so storing
      // deviations costs no flops.
      double d[Q];
#pragma GCC unroll 9
      for (std::size_t i = 0; i < Q; ++i) d[i] = static_cast<double>(in[i][x]);

      double fx = gx;
      double fy = gy;
      if constexpr (HasForce) {
        fx += fx_node[x];
        fy += fy_node[x];
      }
      const double drho = d[0] + d[1] + d[2] + d[3] + d[4] + d[5] + d[6] + d[7] + d[8];
      const double rho = 1.0 + drho;
      const double inv_rho = 1.0 / rho;
      // Velocity with the half-force correction (Guo, Zheng, Shi, PRE 65, 046308, 2002).
      const double ux = (d[1] - d[3] + d[5] - d[6] - d[7] + d[8] + 0.5 * fx) * inv_rho;
      const double uy = (d[2] - d[4] + d[5] + d[6] - d[7] - d[8] + 0.5 * fy) * inv_rho;
      if constexpr (HasForce) {
        ux_node[x] = ux;
        uy_node[x] = uy;
      }
      const double uu = ux * ux + uy * uy;
      const double uf = ux * fx + uy * fy;
      const double omega = HasTau ? 1.0 / tau_node[x] : uniform_omega;

      // f_eq,i - w_i = w_i [drho + rho (3 cu + 4.5 cu^2 - 1.5 uu)]: an even part (in c_i) and
      // an odd one (3 w_i rho cu); Guo's term likewise (even 9 cu cf - 3 uf, odd 3 cf). For the
      // pair (i, o = opposite(i)) the even parts are equal and the odd ones change sign, so
      // each pair is evaluated once: out_i = ... + even + odd, out_o = ... + even - odd.
      if constexpr (C == Collision::bgk) {
        const double keep = 1.0 - omega;
        const double source = 1.0 - 0.5 * omega;
        out[0][x] = static_cast<Stored>(keep * d[0] + omega * d2q9::w[0] * (drho - 1.5 * rho * uu) -
                                        source * d2q9::w[0] * 3.0 * uf);
#pragma GCC unroll 4
        for (const std::size_t i : pair_heads) {
          const std::size_t o = d2q9::opposite[i];
          const double cu = d2q9::cx[i] * ux + d2q9::cy[i] * uy;
          const double cf = d2q9::cx[i] * fx + d2q9::cy[i] * fy;
          const double even = omega * d2q9::w[i] * (drho + rho * (4.5 * cu * cu - 1.5 * uu)) +
                              source * d2q9::w[i] * (9.0 * cu * cf - 3.0 * uf);
          const double odd = omega * d2q9::w[i] * rho * 3.0 * cu + source * d2q9::w[i] * 3.0 * cf;
          out[i][x] = static_cast<Stored>(keep * d[i] + even + odd);
          out[o][x] = static_cast<Stored>(keep * d[o] + even - odd);
        }
      } else {
        // omega- from the magic parameter: (1/omega+ - 1/2)(1/omega- - 1/2) = Lambda. The even
        // part relaxes with omega+, the odd part with omega-.
        const double omega_minus = 1.0 / (trt_magic / (1.0 / omega - 0.5) + 0.5);
        const double source_plus = 1.0 - 0.5 * omega;
        const double source_minus = 1.0 - 0.5 * omega_minus;
        out[0][x] = static_cast<Stored>(d[0] - omega * (d[0] - d2q9::w[0] * (drho - 1.5 * rho * uu)) -
                                        source_plus * d2q9::w[0] * 3.0 * uf);
#pragma GCC unroll 4
        for (const std::size_t i : pair_heads) {
          const std::size_t o = d2q9::opposite[i];
          const double cu = d2q9::cx[i] * ux + d2q9::cy[i] * uy;
          const double cf = d2q9::cx[i] * fx + d2q9::cy[i] * fy;
          const double neq_plus = 0.5 * (d[i] + d[o]) - d2q9::w[i] * (drho + rho * (4.5 * cu * cu - 1.5 * uu));
          const double neq_minus = 0.5 * (d[i] - d[o]) - d2q9::w[i] * rho * 3.0 * cu;
          const double even = source_plus * d2q9::w[i] * (9.0 * cu * cf - 3.0 * uf) - omega * neq_plus;
          const double odd = source_minus * d2q9::w[i] * 3.0 * cf - omega_minus * neq_minus;
          out[i][x] = static_cast<Stored>(d[i] + even + odd);
          out[o][x] = static_cast<Stored>(d[o] + even - odd);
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
