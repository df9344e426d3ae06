#pragma once
// A time-averaged quantity and its standard error.
namespace rbc::analysis {

struct Estimate {
  double mean = 0.0;
  double stderr_ = 0.0;  ///< standard error of the mean (accounts for autocorrelation)
};

}  // namespace rbc::analysis
