#include "claims/curve.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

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

namespace {

// The local vertex of y over x and the parabola's value there (see local_extreme): about the
// extreme inner point.
std::pair<double, double> local_vertex(const std::vector<double>& x, const std::vector<double>& y, int kind) {
  std::size_t b = 1;
  for (std::size_t i = 2; i + 1 < y.size(); ++i)
    if (kind * y[i] > kind * y[b]) b = i;
  const double d1 = (y[b] - y[b - 1]) / (x[b] - x[b - 1]), d2 = (y[b + 1] - y[b]) / (x[b + 1] - x[b]);
  const double c2 = (d2 - d1) / (x[b + 1] - x[b - 1]);
  if (kind * c2 >= 0) return {x[b], y[b]};
  const double at = (x[b - 1] + x[b]) / 2 - d1 / (2 * c2);
  return {at, y[b - 1] + d1 * (at - x[b - 1]) + c2 * (at - x[b - 1]) * (at - x[b])};
}

}  // namespace

LocalExtreme local_extreme(const Curve& c, int kind) {
  const std::size_t n = c.y.size();
  if (n < 3) return {};
  std::vector<double> y;
  for (const Measured& p : c.y) {
    if (!p.ok()) return {};
    y.push_back(p.mean);
  }
  const auto [at, value] = local_vertex(c.x, y, kind);
  // A fixed generator and seed: the same data give the same interval, here and on any machine.
  const std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), 20261224);
  constexpr int draws = 2000;
  std::vector<double> redrawn(n), at_draw, value_draw;
  for (int k = 0; k < draws; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const Measured& p = c.y[i];
      redrawn[i] = p.mean + p.err * (std::isfinite(p.dof) ? gsl_ran_tdist(rng.get(), p.dof) : gsl_ran_ugaussian(rng.get()));
    }
    const auto [a, v] = local_vertex(c.x, redrawn, kind);
    at_draw.push_back(a);
    value_draw.push_back(v);
  }
  const auto error = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    const auto quantile = [&](double q) { return v[static_cast<std::size_t>(q * (draws - 1))]; };
    return (quantile(1 - (1 - confidence) / 2) - quantile((1 - confidence) / 2)) / (2 * t_quantile(INFINITY));
  };
  return {{at, error(at_draw), INFINITY}, {value, error(value_draw), INFINITY}};
}

}  // namespace rbc::claims
