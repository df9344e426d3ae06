#pragma once
// Start of the steady state of a time series, detected from the data by MSER-5
// (White, Simulation 69, 323, 1997; Hoad, Robinson & Davies, J. Oper. Res. Soc. 61, 2010):
// over batch means of 5 samples, drop the first d batches where d minimises
//   MSER(d) = sum_{i >= d} (Y_i - mean_d)^2 / (n - d)^2,   d <= n/2,
// i.e. the truncation that gives the most precise estimate of the mean.
#include <cstddef>
#include <span>

namespace rbc::analysis {

/// Index of the first steady sample (a multiple of `batch`).
std::size_t mser_truncation(std::span<const double> series, std::size_t batch = 5);

/// The steady state of a run starts where the slower of two series has settled: the later of
/// their MSER truncations (`second` may be empty).
std::size_t steady_start(std::span<const double> first, std::span<const double> second);

}  // namespace rbc::analysis
