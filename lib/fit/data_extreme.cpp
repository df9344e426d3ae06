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

constexpr double level = 0.95;  // of the bootstrap interval the errors are taken from
constexpr int draws = 2000;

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
  const auto error = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    const auto quantile = [&](double q) { return v[static_cast<std::size_t>(q * (draws - 1))]; };
    const double tail = (1 - level) / 2;
    return (quantile(1 - tail) - quantile(tail)) / (2 * gsl_cdf_ugaussian_Pinv(1 - tail));
  };
  return DataExtreme{{at, error(at_draw), std::nullopt}, {value, error(value_draw), std::nullopt}};
}

}  // namespace rbc::fit
