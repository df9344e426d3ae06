#pragma once
// The interior maximum (or minimum) of a fitted polynomial within the range of its data, and
// its standard errors by propagating the coefficients' covariance through a numerical
// gradient (delta method). A curve whose extreme value on the range lies at an end has no
// interior optimum: it is reported as rising or falling, never as a fake optimum.
#include <optional>
#include <string>

#include "fit/polynomial_fit.hpp"

namespace rbc::fit {

struct Extremum {
  std::string shape;        ///< "interior", or "rising"/"falling" over the range (no optimum)
  double x = 0, x_err = 0;  ///< position (only for "interior")
  double y = 0, y_err = 0;  ///< value at the extreme (the end value if not interior)
};

/// kind: +1 for the maximum, -1 for the minimum, on [lo, hi].
Extremum find_extremum(const PolynomialFit& fit, double lo, double hi, int kind);

}  // namespace rbc::fit
