#include "units/flat_adhesion.hpp"

#include <cmath>


namespace rbc::units {
namespace {

double lennard_jones(double r) {  // sigma = eps = 1
  const double s6 = std::pow(r, -6);
  return s6 * s6 - 2.0 * s6;
}

}  // namespace


double flat_adhesion_energy(double spacing, double cutoff, double d, double offset) {
  // Node 0 of one line against every node k of the other, per node spacing: by translation
  // symmetry that is the energy per length times the spacing.
  const bool cut = cutoff > 0;
  const double shift = cut ? lennard_jones(cutoff) : 0.0;
  const double reach = cut ? cutoff : 60.0;  // uncut: the tail beyond 60 sigma is < 1e-9
  const auto k_max = static_cast<long>(std::ceil(reach / spacing)) + 1;
  double e = 0.0;
  for (long k = -k_max; k <= k_max; ++k) {
    const double x = static_cast<double>(k) * spacing + offset;
    const double r = std::sqrt(d * d + x * x);
    if (r < reach) e += lennard_jones(r) - shift;
  }
  return e / spacing;
}

FlatAdhesion flat_adhesion(double spacing, double cutoff) {
  constexpr int offsets = 32;
  const auto averaged = [&](double d) {
    double e = 0.0;
    for (int i = 0; i < offsets; ++i)
      e += flat_adhesion_energy(spacing, cutoff, d, spacing * (i + 0.5) / offsets);
    return e / offsets;
  };
  // Golden-section search for the minimum over d in [0.7, 1.3] sigma.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = 0.7, b = 1.3;
  double c = b - g * (b - a), dd = a + g * (b - a);
  double fc = averaged(c), fd = averaged(dd);
  for (int it = 0; it < 80; ++it) {
    if (fc < fd) {
      b = dd;
      dd = c;
      fd = fc;
      c = b - g * (b - a);
      fc = averaged(c);
    } else {
      a = c;
      c = dd;
      fc = fd;
      dd = a + g * (b - a);
      fd = averaged(dd);
    }
  }
  const double d = 0.5 * (a + b);
  // e is in eps/sigma; the constant is -e l0^2 / (eps sigma) = -e spacing^2 (sigma = 1).
  return {-averaged(d) * spacing * spacing, d};
}

}  // namespace rbc::units
