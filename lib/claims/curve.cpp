#include "claims/curve.hpp"

#include <algorithm>
#include <cmath>

#include "claims/select.hpp"

namespace rbc::claims {

Curve curve_of(const results::FitGroup& group) {
  Curve c;
  for (const results::FitPoint& d : group.data) {
    c.x.push_back(d.x);
    c.y.push_back(of_point(d));
  }
  return c;
}

Extremum extremum_of(const Curve& c, int kind) {
  Extremum e;
  const std::size_t n = c.y.size();
  if (n < 2) return e;
  const Measured &front = c.y.front(), &back = c.y.back();
  // The candidate: the inner point whose distance from the nearer end is the most significant
  // (the largest share of its threshold t * err), so that its seeds-needed is the fewest; by the
  // relative distance alone where no error is known.
  double best = -INFINITY;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Measured& p = c.y[i];
    const Measured nearer = kind * (front.mean - back.mean) > 0 ? front : back;
    const Measured d = difference(p, nearer);
    const double rel = kind * d.mean / std::abs(p.mean);
    if (kind * compare(p, front) > 0 && kind * compare(p, back) > 0) {
      e.shown = true;
      e.excess = std::max(e.excess, rel);
    }
    const double score = d.ok() && d.err > 0 ? kind * d.mean / (t_quantile(d.dof) * d.err) : rel;
    if (score > best) {
      best = score;
      e.best_candidate = {kind * d.mean, d.err, d.dof};
      e.best_x = c.x[i];
    }
  }
  // Monotonic needs an inner point to lie beyond: two points alone say nothing of the interior
  // (a group of a study only partly run).
  for (const bool last : {false, true}) {
    if (n < 3) break;
    const std::size_t end = last ? n - 1 : 0;
    bool beyond = true;
    double smallest = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == end) continue;
      beyond = beyond && kind * compare(c.y[end], c.y[k]) > 0;
      smallest = std::min(smallest, kind * (c.y[end].mean - c.y[k].mean) / std::abs(c.y[end].mean));
    }
    if (beyond) {
      e.monotonic = true;
      e.rising = last;
      e.end_excess = smallest;
    }
  }
  return e;
}

}  // namespace rbc::claims
