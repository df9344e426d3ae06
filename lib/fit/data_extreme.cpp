#include "fit/data_extreme.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace rbc::fit {
namespace {

constexpr double level = 0.95, inner_level = 0.6827;  // the percentile intervals read off the draws
constexpr int draws = 2000;

struct Spread {
  double err, dof;
};

// The t distribution's ratio of its `level` to its `inner_level` quantile at dof nu: 1.96/1 for
// the normal, rising as the tails grow heavier (6.9 at one dof).
double tail_ratio(double nu) {
  const auto q = [nu](double l) { return std::isfinite(nu) ? gsl_cdf_tdist_Pinv(0.5 + l / 2, nu) : gsl_cdf_ugaussian_Pinv(0.5 + l / 2); };
  return q(level) / q(inner_level);
}

// The draws as an error and its dof (see data_extreme.hpp).
Spread spread_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto half_width = [&](double l) {
    const auto quantile = [&](double q) { return v[static_cast<std::size_t>(q * (draws - 1))]; };
    return (quantile(0.5 + l / 2) - quantile(0.5 - l / 2)) / 2;
  };
  const double outer = half_width(level), inner = half_width(inner_level);
  const double ratio = inner > 0 ? outer / inner : 0;
  double nu = INFINITY;
  if (ratio >= tail_ratio(1)) {
    nu = 1;
  } else if (ratio > tail_ratio(INFINITY)) {
    double lo = 1, hi = 1e6;  // tail_ratio falls with nu: bisect in ln nu
    for (int it = 0; it < 60; ++it) {
      const double mid = std::sqrt(lo * hi);
      (tail_ratio(mid) > ratio ? lo : hi) = mid;
    }
    nu = std::sqrt(lo * hi);
  }
  const double t = std::isfinite(nu) ? gsl_cdf_tdist_Pinv(0.5 + level / 2, nu) : gsl_cdf_ugaussian_Pinv(0.5 + level / 2);
  return {outer / t, nu};
}

// The vertex about the extreme inner point of y over x, and the parabola's value there.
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

std::optional<DataExtreme> data_extreme(const std::vector<results::FitPoint>& points, int kind) {
  const std::size_t n = points.size();
  if (n < 3) return std::nullopt;
  std::vector<double> x, y;
  for (const results::FitPoint& p : points) {
    if (!std::isfinite(p.y) || !std::isfinite(p.stderr_) || !(p.dof > 0)) return std::nullopt;
    x.push_back(p.x);
    y.push_back(p.y);
  }
  const auto most = kind > 0 ? std::max_element(y.begin(), y.end()) : std::min_element(y.begin(), y.end());
  if (most == y.begin() || most == y.end() - 1) return std::nullopt;
  const auto [at, value] = local_vertex(x, y, kind);
  const std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), 20261224);
  std::vector<double> redrawn(n), at_draw, value_draw;
  for (int k = 0; k < draws; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const results::FitPoint& p = points[i];
      redrawn[i] = p.y + p.stderr_ * (std::isfinite(p.dof) ? gsl_ran_tdist(rng.get(), p.dof) : gsl_ran_ugaussian(rng.get()));
    }
    const auto [a, v] = local_vertex(x, redrawn, kind);
    at_draw.push_back(a);
    value_draw.push_back(v);
  }
  const Spread a = spread_of(std::move(at_draw)), v = spread_of(std::move(value_draw));
  return DataExtreme{{at, a.err, std::nullopt}, {value, v.err, std::nullopt}, a.dof, v.dof};
}

}  // namespace rbc::fit
