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
/// exceeds it by more than their combined uncertainty (the plateau; testing against level k's
/// uncertainty alone lets the noise of the deep levels, 8-15 blocks, push the choice to the
/// deepest level). Series of fewer than 2 samples are refused with std::invalid_argument.
Estimate block_average(std::span<const double> series);

/// The same, with the number of blocks at the level chosen: a series shorter than a few
/// correlation times never levels off and ends at the deepest level (8-15 blocks), where the
/// error is underestimated; many blocks at the plateau (say >= 32) mean the error can be trusted.
struct Blocked {
  Estimate estimate;
  long blocks;
};
Blocked block_average_with_blocks(std::span<const double> series);

}  // namespace rbc::analysis
