#pragma once
// A profile's measured resolution bias: how far its values lie from a converged reference
// (make study-tradeoff, make study-extremes; docs/accuracy.md), as the range of relative changes measured
// over the study's cases. A verdict never rests on an effect smaller than that: a level (a
// value compared with the seed's number) can be off by the range itself, a difference between
// two cases of one profile by the range's width, since a bias common to both cancels.
#include <cmath>
#include <string>

namespace rbc::analysis {

struct BiasRange {
  double lo = NAN, hi = NAN;  ///< relative: value / reference - 1
  bool measured() const { return std::isfinite(lo) && std::isfinite(hi); }
  /// The largest part of a relative difference between two cases the bias can make.
  double width() const { return hi - lo; }
};

struct ResolutionBias {
  BiasRange flux_ratio;  ///< of Qc/Q0
  /// Of [eta]; also a bound for eta_eff/eta0, whose excess over 1 is phi [eta].
  BiasRange viscosity;
  std::string measured_by;  ///< where the numbers come from
};

}  // namespace rbc::analysis
