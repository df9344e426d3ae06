#pragma once
// Where a group's data put their extreme and its value, with no model over the whole range:
// the vertex of the parabola through the extreme inner point and its two neighbours (the point
// itself where they do not curve the right way). Q_c/Q_0(phi) can peak more sharply than the
// hematocrit fit's cubic follows; the cubic's vertex then lies off the data's peak and its
// maximum below it, while the points about the peak still say where it is.
//
// Errors: a parametric bootstrap, every point redrawn from Student's t with its error and dof
// and the extreme point chosen anew each time, so that the choice is in them. The draws are
// summed up as an error and its dof like every other estimate: the dof whose t quantiles have
// the draws' ratio of 95 % to 68 % percentile half-widths (infinite for tails no heavier than
// the normal's, at least 1), and the error that puts mean -+ t * error on the 95 % percentile
// interval. Two seeds a point then give about one dof and their spread as the error, as a
// pooled point of two seeds does. Over a smooth peak the 95 % intervals cover more often than
// they say (data_extreme_test); the propagated error of the vertex alone covered 84 % at a
// nominal 95 %, a five-point local least-squares parabola 88 %.
#include <optional>
#include <vector>

#include "results/optimum_fit.hpp"

namespace rbc::fit {

struct DataExtreme {
  results::Estimate at, value;
  double at_dof = 0, value_dof = 0;  ///< the dof of their errors (infinity: normal)
};

/// kind = +1 for a maximum, -1 for a minimum. Nothing with fewer than three points, or where the
/// most extreme point is an end of the range (the data's extreme is not inside it). The same
/// data give the same errors on any machine (GSL's mt19937, a fixed seed).
std::optional<DataExtreme> data_extreme(const std::vector<results::FitPoint>& points, int kind);

}  // namespace rbc::fit
