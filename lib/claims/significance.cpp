#include "claims/significance.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>

namespace rbc::claims {

double t_quantile(double dof) {
  const double p = 1 - (1 - confidence) / 2;
  return std::isfinite(dof) ? gsl_cdf_tdist_Pinv(p, dof) : gsl_cdf_ugaussian_Pinv(p);
}

double welch_dof(const Measured& a, const Measured& b) {
  const double va = a.err * a.err, vb = b.err * b.err;
  const double den = (std::isfinite(a.dof) ? va * va / a.dof : 0) + (std::isfinite(b.dof) ? vb * vb / b.dof : 0);
  if (den == 0) return std::isfinite(a.dof) ? a.dof : b.dof;  // both known, or one error zero
  return (va + vb) * (va + vb) / den;
}

Measured difference(const Measured& a, const Measured& b) {
  return {a.mean - b.mean, std::hypot(a.err, b.err), welch_dof(a, b)};
}

Measured relative_change(const Measured& a, const Measured& b) {
  const double r = a.mean / b.mean;
  const Measured ra{a.mean, a.err / std::abs(b.mean), a.dof}, rb{b.mean, std::abs(r) * b.err / std::abs(b.mean), b.dof};
  return {r - 1, std::hypot(ra.err, rb.err), welch_dof(ra, rb)};
}

Interval interval(const Measured& m) {
  const double h = t_quantile(m.dof) * m.err;
  return {m.mean - h, m.mean + h};
}

int compare(const Measured& a, const Measured& b) {
  if (!a.ok() || !b.ok()) return 0;
  const Measured d = difference(a, b);
  const double s = t_quantile(d.dof) * d.err;
  return d.mean > s ? 1 : d.mean < -s ? -1 : 0;
}

int compare(const Measured& a, double b) { return compare(a, Measured{b, 0.0}); }

double poisson_upper(double count) {
  return 0.5 * gsl_cdf_chisq_Pinv(1 - (1 - confidence) / 2, 2 * (count + 1));
}

int seeds_needed(double effect, double err, int seeds, int cap) {
  if (!(err > 0) || seeds < 1) return -1;
  for (int n = std::max(seeds, 2); n <= cap; ++n)
    if (std::abs(effect) > t_quantile(n - 1) * err * std::sqrt(static_cast<double>(seeds) / n))
      return n == seeds ? 0 : n;
  return -1;
}

}  // namespace rbc::claims
