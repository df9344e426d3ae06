#pragma once
// Short-range repulsion between membrane nodes and the channel walls (y = 0 and y = W).
// Within `range` of a wall a node feels
//     f = strength (1 - h/range)^2,   E = strength range (1 - h/range)^3 / 3,
// pointing away from the wall (h the distance to it): zero with zero slope at h = range, finite
// at the wall. The range is the kernel's half-width, so the force acts exactly where the
// interpolation stencil would otherwise start to reach past the wall; the strength is set in
// units of the membrane's stretching force (suspension/cell_forces.hpp), large enough that
// viscous forces cannot push a node through.
#include <algorithm>

#include "membrane/vec2.hpp"

namespace rbc::contact {

struct WallRepulsion {
  double width = 0;     ///< W: walls at 0 and W
  double range = 0;     ///< distance below which the force acts
  double strength = 0;  ///< force at the wall

  // Branch-free (s clamped at 0 beyond the range), so a loop over nodes vectorises.
  membrane::Vec2 force(membrane::Vec2 p) const {
    const double lower = std::max(0.0, 1.0 - p.y / range);
    const double upper = std::max(0.0, 1.0 - (width - p.y) / range);
    return {0.0, strength * lower * lower - strength * upper * upper};
  }

  double energy(membrane::Vec2 p) const {
    double e = 0.0;
    for (const double h : {p.y, width - p.y})
      if (h < range) {
        const double s = 1.0 - h / range;
        e += strength * range * s * s * s / 3.0;
      }
    return e;
  }
};

}  // namespace rbc::contact
