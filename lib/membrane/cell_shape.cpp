#include "membrane/cell_shape.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "membrane/cell_geometry.hpp"

namespace rbc::membrane {

std::vector<Vec2> ellipse(double a, double b, int nodes) {
  // Arc length by fine chords (64 per node: position error ~1e-5 of the spacing), inverted by
  // linear interpolation in the parameter t.
  const std::size_t n = static_cast<std::size_t>(nodes);
  const std::size_t fine = 64 * n;
  const auto point = [&](double t) { return Vec2{a * std::cos(t), b * std::sin(t)}; };
  std::vector<double> s(fine + 1, 0.0);
  for (std::size_t k = 1; k <= fine; ++k) {
    const double t0 = 2.0 * std::numbers::pi * static_cast<double>(k - 1) / static_cast<double>(fine);
    const double t1 = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(fine);
    s[k] = s[k - 1] + norm(point(t1) - point(t0));
  }
  std::vector<Vec2> r(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double target = s[fine] * static_cast<double>(i) / static_cast<double>(n);
    while (s[k + 1] < target) ++k;
    const double frac = (target - s[k]) / (s[k + 1] - s[k]);
    r[i] = point(2.0 * std::numbers::pi * (static_cast<double>(k) + frac) / static_cast<double>(fine));
  }
  return r;
}

std::vector<Vec2> equal_edge_ellipse(double a, double b, int nodes) {
  // Shooting on the edge length c: step from t = 0 by chords of length c (each step a Newton
  // solve of |P(t) - P(t_k)| = c in the parameter t) and adjust c by secant iterations until
  // the n-th step closes the loop at t = 2 pi. The end point is smooth and monotonic in c.
  const double two_pi = 2.0 * std::numbers::pi;
  const auto point = [&](double t) { return Vec2{a * std::cos(t), b * std::sin(t)}; };
  const auto tangent = [&](double t) { return Vec2{-a * std::sin(t), b * std::cos(t)}; };
  const std::size_t n = static_cast<std::size_t>(nodes);
  std::vector<double> t(n + 1, 0.0);
  const auto walk = [&](double c) {
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 from = point(t[k]);
      double s = t[k] + c / norm(tangent(t[k]));
      for (int it = 0; it < 30; ++it) {
        const Vec2 d = point(s) - from;
        const double l = norm(d);
        const double step = (l - c) / (dot(d, tangent(s)) / l);
        s -= step;
        if (std::abs(step) < 1e-15) break;
      }
      t[k + 1] = s;
    }
    return t[n] - two_pi;
  };
  double c0 = perimeter(ellipse(a, b, nodes)) / nodes, c1 = 1.001 * c0;
  double e0 = walk(c0), e1 = walk(c1);
  for (int it = 0; it < 50 && e1 != 0.0 && std::abs(c1 - c0) > 1e-15 * c1; ++it) {
    const double c2 = c1 - e1 * (c1 - c0) / (e1 - e0);
    c0 = c1;
    e0 = e1;
    c1 = c2;
    e1 = walk(c1);
  }
  walk(c1);
  std::vector<Vec2> r(n);
  for (std::size_t k = 0; k < n; ++k) r[k] = point(t[k]);
  return r;
}

std::vector<Vec2> reduced_area_cell(double target, double radius, int nodes, Vec2 centre,
                                    double angle) {
  if (!(target > 0 && target < 1))
    throw std::invalid_argument(fmt::format("reduced area must be in (0, 1), not {}", target));
  const auto shape = [&](double aspect) { return equal_edge_ellipse(1.0, aspect, nodes); };
  // The reduced area of the polygon grows with the aspect ratio b/a in (0, 1]: bisect.
  if (reduced_area(shape(1.0)) <= target)
    throw std::invalid_argument(fmt::format(
        "a polygon of {} nodes cannot have reduced area {} (at most {:.6f})", nodes, target,
        reduced_area(shape(1.0))));
  double lo = 1e-3, hi = 1.0;
  for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    (reduced_area(shape(mid)) < target ? lo : hi) = mid;
  }
  std::vector<Vec2> r = shape(0.5 * (lo + hi));
  const double scale = radius * std::sqrt(std::numbers::pi / area(r));
  const double c = std::cos(angle), s = std::sin(angle);
  for (Vec2& p : r) {
    const Vec2 q = scale * p;
    p = centre + Vec2{c * q.x - s * q.y, s * q.x + c * q.y};
  }
  return r;
}

}  // namespace rbc::membrane
