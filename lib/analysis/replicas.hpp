#pragma once
// Pooling replicas' estimates (results/pool.hpp pools whole averages with it).
//
// One run is one realisation of the cells' arrangement; its block-averaging error (stderr in
// avg.json) covers the fluctuations about that arrangement but not the arrangement itself,
// whose run-to-run spread is several times larger (docs/accuracy.md). For N replicas with
// means m_k and block errors s_k an estimate pools to
//     mean = (1/N) sum m_k,
//     stderr = sqrt(max(S^2, (1/N) sum s_k^2) / N),  S^2 = sum (m_k - mean)^2 / (N - 1),
// i.e. the standard error of the mean of N independent runs from their own spread S, never
// below what their block errors alone give (with 2-3 replicas S itself is uncertain, and may
// come out small by chance). S is kept as the point's replica_sd.
#include <vector>

namespace rbc::analysis {

/// One estimate pooled over N >= 2 replicas with means m_k and block errors s_k (above).
struct Pooled {
  double mean = 0;     ///< (1/N) sum m_k
  double error = 0;    ///< the pooled standard error of the mean
  double spread = 0;   ///< S, the sample sd of the m_k: the run-to-run spread of one run
  double typical = 0;  ///< (1/N) sum s_k, a single run's own block error
};
/// Throws std::invalid_argument for fewer than two means or sizes that differ.
Pooled pool_estimate(const std::vector<double>& means, const std::vector<double>& errors);

}  // namespace rbc::analysis
