#include "membrane/cell_geometry.hpp"

#include <cmath>
#include <numbers>

namespace rbc::membrane {

double area(std::span<const Vec2> r) {
  const std::size_t n = r.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice += cross(r[i], r[(i + 1) % n]);
  return 0.5 * twice;
}

double perimeter(std::span<const Vec2> r) {
  const std::size_t n = r.size();
  double p = 0.0;
  for (std::size_t i = 0; i < n; ++i) p += norm(r[(i + 1) % n] - r[i]);
  return p;
}

Vec2 centroid(std::span<const Vec2> r) {
  // Relative to the first node, so that far-travelled (unwrapped) cells lose no digits.
  const std::size_t n = r.size();
  const Vec2 o = r[0];
  double twice_area = 0.0;
  Vec2 m;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = r[i] - o;
    const Vec2 b = r[(i + 1) % n] - o;
    const double c = cross(a, b);
    twice_area += c;
    m += c * (a + b);
  }
  return o + (1.0 / (3.0 * twice_area)) * m;
}

double reduced_area(std::span<const Vec2> r) {
  const double p = perimeter(r) / (2.0 * std::numbers::pi);
  return area(r) / std::numbers::pi / (p * p);
}

Orientation orientation(std::span<const Vec2> r) {
  // Second moments of the polygon about its centroid (sum over the triangles centroid-a-b).
  const std::size_t n = r.size();
  const Vec2 c = centroid(r);
  double ixx = 0.0, iyy = 0.0, ixy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = r[i] - c;
    const Vec2 b = r[(i + 1) % n] - c;
    const double w = cross(a, b) / 12.0;
    ixx += w * (a.x * a.x + a.x * b.x + b.x * b.x);
    iyy += w * (a.y * a.y + a.y * b.y + b.y * b.y);
    ixy += w * (2.0 * a.x * a.y + a.x * b.y + b.x * a.y + 2.0 * b.x * b.y) / 2.0;
  }
  // Long axis: eigenvector of the largest eigenvalue of [[ixx, ixy], [ixy, iyy]].
  const double angle = 0.5 * std::atan2(2.0 * ixy, ixx - iyy);
  const double mean = 0.5 * (ixx + iyy);
  const double half_gap = std::hypot(0.5 * (ixx - iyy), ixy);
  return {angle, (mean + half_gap) / (mean - half_gap)};
}

double unwrap_axis_angle(double angle, double previous) {
  return angle + std::numbers::pi * std::round((previous - angle) / std::numbers::pi);
}

}  // namespace rbc::membrane
