#pragma once
// Standard error of the mean of a correlated time series by blocking
// (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989): pairwise-average the series level by
// level; the naive error of the block means grows with block length until blocks are longer
// than the correlation time, then levels off. The estimate is taken where it levels off.
#include <span>
#include <vector>

#include "analysis/estimate.hpp"

namespace rbc::analysis {

struct BlockingLevel {
  int level;         ///< block length 2^level samples
  long blocks;       ///< number of blocks at this level
  double error;      ///< naive standard error from these blocks
  double error_err;  ///< its own uncertainty, error / sqrt(2 (blocks - 1))
};

/// Every blocking level with at least `min_blocks` blocks.
std::vector<BlockingLevel> blocking_levels(std::span<const double> series, long min_blocks = 8);

/// Mean and standard error; the error is that of the first level from which no deeper level
/// exceeds it by more than its uncertainty (the plateau). Series of fewer than 2 samples are
/// refused with std::invalid_argument.
Estimate block_average(std::span<const double> series);

}  // namespace rbc::analysis
