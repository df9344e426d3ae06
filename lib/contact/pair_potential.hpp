#pragma once
// Forces between membrane nodes of different cells (DESIGN.md sec. 1), as functions of r:
//   adhesion  E_a(r) = eps [(sigma/r)^12 - 2 (sigma/r)^6] - E_a(r_c)   for r < r_c, else 0
//             (the seed's Lennard-Jones form: minimum -eps at r = sigma; cut at r_c and
//             shifted so the energy is continuous there)
//   contact   E_c(r) = eps_c [(sigma/r)^12 - 2 (sigma/r)^6 + 1]         for r < sigma, else 0
//             (its purely repulsive core, Weeks-Chandler-Andersen style: zero with zero slope at
//             r = sigma, so it acts only where membranes touch; keeps cells from crossing when
//             adhesion is off or weak)
// The pair energy is E_a + E_c.
namespace rbc::contact {

struct PairPotential {
  double epsilon = 0;          ///< adhesion well depth eps (0: no adhesion)
  double sigma = 0;            ///< position of the minimum
  double cutoff = 0;           ///< r_c
  double contact_epsilon = 0;  ///< eps_c

  /// Largest distance at which any force acts.
  double range() const { return epsilon > 0 ? cutoff : sigma; }

  double energy(double r) const {
    double e = 0.0;
    if (epsilon > 0 && r < cutoff) e += epsilon * (lj(sigma / r) - lj(sigma / cutoff));
    if (r < sigma) e += contact_epsilon * (lj(sigma / r) + 1.0);
    return e;
  }

  /// -dE/dr divided by r, from r^2: the force on node i from node j is this times (r_i - r_j).
  double force_over_r(double r2) const {
    const double s2 = sigma * sigma / r2;
    const double s6 = s2 * s2 * s2;
    // d/dr [(s/r)^12 - 2 (s/r)^6] = -12/r [(s/r)^12 - (s/r)^6]
    const double core = 12.0 * (s6 * s6 - s6) / r2;
    double f = 0.0;
    if (epsilon > 0 && r2 < cutoff * cutoff) f += epsilon * core;
    if (r2 < sigma * sigma) f += contact_epsilon * core;
    return f;
  }

 private:
  static double lj(double s) {
    const double s6 = s * s * s * s * s * s;
    return s6 * s6 - 2.0 * s6;
  }
};

}  // namespace rbc::contact
