#pragma once
// Whether two closed membranes (unwrapped node polygons) have crossed: a node of one inside the
// other, by the even-odd rule, tried both ways. Cells near the periodic edge are compared at
// the nearest image of their first nodes (`length` > 0: the channel's period).
#include <cmath>
#include <span>
#include <vector>

#include "membrane/vec2.hpp"

namespace rbc::validation {

inline bool inside(membrane::Vec2 r, std::span<const membrane::Vec2> polygon) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    if ((polygon[i].y > r.y) != (polygon[j].y > r.y) &&
        r.x < (polygon[j].x - polygon[i].x) * (r.y - polygon[i].y) / (polygon[j].y - polygon[i].y) +
                  polygon[i].x)
      in = !in;
  return in;
}

inline bool membranes_cross(std::span<const membrane::Vec2> a, std::span<const membrane::Vec2> b,
                            double length = 0) {
  double shift = 0;
  if (length > 0) shift = length * std::round((a[0].x - b[0].x) / length);
  std::vector<membrane::Vec2> moved(b.begin(), b.end());
  for (membrane::Vec2& r : moved) r.x += shift;
  for (const membrane::Vec2& r : a)
    if (inside(r, moved)) return true;
  for (const membrane::Vec2& r : moved)
    if (inside(r, a)) return true;
  return false;
}

}  // namespace rbc::validation
