#pragma once
// Regularised delta functions of the immersed-boundary method (Peskin, Acta Numerica 11, 2002,
// sec. 6; Krueger et al. 2017, sec. 11.2.2): phi(r) in one dimension, used as phi(dx) phi(dy).
// All three satisfy sum_j phi(x - x_j) = 1 and sum_j (x_j - x) phi(x - x_j) = 0 for any x, so
// constants and linear fields are interpolated exactly and spread force and torque are kept.
#include <cmath>
#include <string_view>

namespace rbc::ibm {

enum class Kernel { peskin2, peskin3, peskin4 };

Kernel parse_kernel(std::string_view name);  // "peskin2" | "peskin3" | "peskin4"
std::string_view to_string(Kernel k);

/// Half-width of the support: phi(r) = 0 for |r| >= support(k).
constexpr double support(Kernel k) {
  return k == Kernel::peskin2 ? 1.0 : k == Kernel::peskin3 ? 1.5 : 2.0;
}
/// Number of lattice nodes per direction the kernel touches.
constexpr int width(Kernel k) { return k == Kernel::peskin2 ? 2 : k == Kernel::peskin3 ? 3 : 4; }

inline double weight(Kernel k, double r) {
  const double a = std::abs(r);
  switch (k) {
    case Kernel::peskin2:
      return a < 1.0 ? 1.0 - a : 0.0;
    case Kernel::peskin3:
      if (a < 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
      if (a < 1.5) return (5.0 - 3.0 * a - std::sqrt(-2.0 + 6.0 * a - 3.0 * a * a)) / 6.0;
      return 0.0;
    case Kernel::peskin4:
      if (a < 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
      if (a < 2.0) return (5.0 - 2.0 * a - std::sqrt(-7.0 + 12.0 * a - 4.0 * a * a)) / 8.0;
      return 0.0;
  }
  return 0.0;
}

/// The four Peskin 4-point weights of a point a fraction t in [0, 1) of the way from node j to
/// node j + 1, for nodes j - 1, j, j + 1, j + 2. All four share one square root:
/// phi(t), phi(1 - t), phi(1 + t) and phi(2 - t) all contain q = sqrt(1 + 4t - 4t^2).
inline double peskin4_root(double t) { return std::sqrt(1.0 + 4.0 * t - 4.0 * t * t); }
inline void peskin4_weights(double t, double q, double* w) {
  w[0] = 0.125 * (3.0 - 2.0 * t - q);
  w[1] = 0.125 * (3.0 - 2.0 * t + q);
  w[2] = 0.125 * (1.0 + 2.0 * t + q);
  w[3] = 0.125 * (1.0 + 2.0 * t - q);
}
inline void peskin4_weights(double t, double* w) { peskin4_weights(t, peskin4_root(t), w); }

}  // namespace rbc::ibm
