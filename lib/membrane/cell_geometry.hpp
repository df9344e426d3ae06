#pragma once
// Geometry of one closed membrane: N nodes, counter-clockwise, stored unwrapped (a cell that
// straddles the periodic edge keeps continuous coordinates; only the lattice wraps them).
#include <span>

#include "membrane/vec2.hpp"

namespace rbc::membrane {

/// Enclosed (signed, positive counter-clockwise) area of the polygon.
double area(std::span<const Vec2> nodes);
/// Sum of the edge lengths.
double perimeter(std::span<const Vec2> nodes);
/// Area-weighted centroid of the enclosed region.
Vec2 centroid(std::span<const Vec2> nodes);
/// Reduced area (A/pi) / (P/2pi)^2: 1 for a circle.
double reduced_area(std::span<const Vec2> nodes);

/// Orientation of the region's long axis from its second area moments: angle to the x axis in
/// (-pi/2, pi/2], and the ratio of the principal moments (>= 1; 1 for a circle).
struct Orientation {
  double angle;
  double moment_ratio;
};
Orientation orientation(std::span<const Vec2> nodes);

/// Takes `angle`, defined modulo pi, to the branch nearest `previous`, so that a tumbling
/// cell's angle accumulates continuously instead of jumping back by pi.
double unwrap_axis_angle(double angle, double previous);

}  // namespace rbc::membrane
