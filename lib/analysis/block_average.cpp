#include "analysis/block_average.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rbc::analysis {

std::vector<BlockingLevel> blocking_levels(std::span<const double> series, long min_blocks) {
  std::vector<double> blocks(series.begin(), series.end());
  std::vector<BlockingLevel> levels;
  for (int level = 0; static_cast<long>(blocks.size()) >= std::max(2L, min_blocks); ++level) {
    const auto n = static_cast<long>(blocks.size());
    const double mean = std::accumulate(blocks.begin(), blocks.end(), 0.0) / static_cast<double>(n);
    double ss = 0.0;
    for (const double b : blocks) ss += (b - mean) * (b - mean);
    const double error = std::sqrt(ss / static_cast<double>(n) / static_cast<double>(n - 1));
    levels.push_back({level, n, error, error / std::sqrt(2.0 * static_cast<double>(n - 1))});
    std::vector<double> coarser(blocks.size() / 2);
    for (std::size_t i = 0; i < coarser.size(); ++i)
      coarser[i] = 0.5 * (blocks[2 * i] + blocks[2 * i + 1]);
    blocks.swap(coarser);
  }
  return levels;
}

Blocked block_average_with_blocks(std::span<const double> series) {
  if (series.size() < 2) throw std::invalid_argument("a mean with an error needs two samples");
  const double mean =
      std::accumulate(series.begin(), series.end(), 0.0) / static_cast<double>(series.size());
  const auto levels = blocking_levels(series);
  if (levels.empty()) {  // too short to block: the naive error is all there is
    const BlockingLevel naive = blocking_levels(series, 2).front();
    return {{mean, naive.error}, naive.blocks};
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    bool plateau = true;
    for (std::size_t j = k + 1; j < levels.size(); ++j)
      if (levels[j].error - levels[k].error > std::hypot(levels[k].error_err, levels[j].error_err))
        plateau = false;
    if (plateau) return {{mean, levels[k].error}, levels[k].blocks};
  }
  return {{mean, levels.back().error}, levels.back().blocks};
}

Estimate block_average(std::span<const double> series) {
  return block_average_with_blocks(series).estimate;
}

}  // namespace rbc::analysis
