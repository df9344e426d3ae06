#pragma once
// What a measured curve's data show of an extreme, with no fitted curve in between: an
// interior extreme is shown when some inner point lies significantly beyond both end points; a
// monotonic curve when an end point lies significantly beyond every other point. A fit puts
// its vertex inside the range whenever it curves the right way, even over data that only rise.
#include <cmath>
#include <vector>

#include "claims/significance.hpp"
#include "results/optimum_fit.hpp"

namespace rbc::claims {

struct Curve {
  std::vector<double> x;
  std::vector<Measured> y;
};

/// A fit group's data as a curve of its observable against its variable, each point with its own
/// dof (its seeds', or the source fit's for a point that is another fit's value).
Curve curve_of(const results::FitGroup& group);

struct Extremum {
  bool shown = false;      ///< an inner point significantly beyond both ends
  double excess = 0;       ///< the best such point's smaller relative distance from the ends
  bool monotonic = false;  ///< an end point significantly beyond every other point (three or more)
  bool rising = false;     ///< ... and it is the last (kind = +1: the curve still rises at its end)
  double end_excess = 0;   ///< that end's smallest relative distance from the others
  /// The inner point nearest to being shown (its distance from the nearer end the largest share
  /// of its significance threshold): that distance and its error (for the seeds it would need),
  /// NaN if the curve has no inner point; best_x is where it lies.
  Measured best_candidate;
  double best_x = NAN;
};

/// kind = +1 for a maximum, -1 for a minimum.
Extremum extremum_of(const Curve& c, int kind);

}  // namespace rbc::claims
