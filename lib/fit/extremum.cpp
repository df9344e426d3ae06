#include "fit/extremum.hpp"

#include <cmath>
#include <stdexcept>

namespace rbc::fit {
namespace {

constexpr int samples = 400;

// The interior root of the derivative where kind * y peaks, by bisection between the samples
// that bracket the best sample; nullopt if the best sample is an end of the range.
std::optional<double> interior(const PolynomialFit& f, double lo, double hi, int kind) {
  int best = 0;
  double best_y = -INFINITY;
  for (int i = 0; i <= samples; ++i) {
    const double y = kind * f(lo + (hi - lo) * i / samples);
    if (y > best_y) {
      best_y = y;
      best = i;
    }
  }
  if (best == 0 || best == samples) return std::nullopt;
  double a = lo + (hi - lo) * (best - 1) / samples, b = lo + (hi - lo) * (best + 1) / samples;
  // kind * f' goes from >= 0 at a to <= 0 at b.
  for (int it = 0; it < 200 && b - a > 1e-14 * (1 + std::abs(a)); ++it) {
    const double m = 0.5 * (a + b);
    (kind * f.derivative(m) > 0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

Extremum find_extremum(const PolynomialFit& fit, double lo, double hi, int kind) {
  if (!(hi > lo)) throw std::invalid_argument("extremum: empty range");
  Extremum e;
  const std::optional<double> x = interior(fit, lo, hi, kind);
  if (!x) {
    e.shape = fit(hi) > fit(lo) ? "rising" : "falling";
    e.y = kind * fit(hi) > kind * fit(lo) ? fit(hi) : fit(lo);
    return e;
  }
  e.shape = "interior";
  e.x = *x;
  e.y = fit(*x);
  // Delta method: gradients of x* and y* with respect to the coefficients, by central differences.
  const std::size_t p = fit.coefficients.size();
  std::vector<double> gx(p), gy(p);
  for (std::size_t k = 0; k < p; ++k) {
    const double h = 1e-6 * std::max(std::abs(fit.coefficients[k]), std::sqrt(fit.covariance[k * p + k]));
    PolynomialFit up = fit, down = fit;
    up.coefficients[k] += h;
    down.coefficients[k] -= h;
    const auto xu = interior(up, lo, hi, kind), xd = interior(down, lo, hi, kind);
    if (!xu || !xd) throw std::runtime_error("extremum: optimum at the edge of the range");
    gx[k] = (*xu - *xd) / (2 * h);
    gy[k] = (up(*xu) - down(*xd)) / (2 * h);
  }
  double vx = 0, vy = 0;
  for (std::size_t k = 0; k < p; ++k)
    for (std::size_t l = 0; l < p; ++l) {
      vx += gx[k] * fit.covariance[k * p + l] * gx[l];
      vy += gy[k] * fit.covariance[k * p + l] * gy[l];
    }
  e.x_err = std::sqrt(vx);
  e.y_err = std::sqrt(vy);
  return e;
}

}  // namespace rbc::fit
