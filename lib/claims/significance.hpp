#pragma once
// Significance with few seeds. A measured value carries its standard error and the degrees of
// freedom of that error: N - 1 for the mean of N placement seeds, whose error comes from their
// own spread (analysis/replicas.hpp), and infinity for an error taken as known (one run's block
// error). Two values differ significantly when their difference exceeds the two-sided Student's
// t quantile at `confidence` times its combined error, the degrees of freedom of the two errors
// combined by Welch and Satterthwaite. Two seeds give t = 12.7, four 3.18, eight 2.36: the
// spread of two seeds is no known normal error.
#include <cmath>
#include <limits>

namespace rbc::claims {

/// The two-sided level of every interval and test of the judge.
inline constexpr double confidence = 0.95;

struct Measured {
  double mean = NAN;
  double err = NAN;
  double dof = std::numeric_limits<double>::infinity();
  bool ok() const { return std::isfinite(mean) && std::isfinite(err) && err >= 0 && dof > 0; }
};

/// The two-sided t quantile at `confidence` with `dof` degrees of freedom (the normal one for
/// an infinite dof).
double t_quantile(double dof);

/// The Welch-Satterthwaite degrees of freedom of a - b.
double welch_dof(const Measured& a, const Measured& b);

/// a - b, with the combined error and degrees of freedom.
Measured difference(const Measured& a, const Measured& b);

/// a / b - 1 (a relative change), its error by the delta method.
Measured relative_change(const Measured& a, const Measured& b);

struct Interval {
  double lo = NAN, hi = NAN;
};
/// mean -+ t * err.
Interval interval(const Measured& m);

/// +1: a significantly above b; -1: significantly below; 0: not resolved.
int compare(const Measured& a, const Measured& b);
/// The same against an exact number.
int compare(const Measured& a, double b);

/// The exact (Garwood) upper limit of a Poisson mean, given `count` events, at the two-sided
/// `confidence`: 3.69 for none.
double poisson_upper(double count);

/// The number of seeds at which an effect of this size, measured with error `err` on `seeds`
/// seeds, would become significant, if the error falls as 1/sqrt(seeds) and the effect stays;
/// 0 where it already is, -1 where no number up to `cap` makes it.
int seeds_needed(double effect, double err, int seeds, int cap = 64);

}  // namespace rbc::claims
