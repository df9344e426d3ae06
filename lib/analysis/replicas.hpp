#pragma once
// Pooling replicas: the avg.json files of runs that differ only in the placement seed
// (study/study.hpp, "replicated") become one record per point, read by the fits, the curves
// and the claims in place of single runs.
//
// One run is one realisation of the cells' arrangement; its block-averaging error (stderr in
// avg.json) covers the fluctuations about that arrangement but not the arrangement itself,
// whose run-to-run spread was measured 10-15x larger (docs/accuracy.md). For N replicas with
// means m_k and block errors s_k an estimate pools to
//     mean = (1/N) sum m_k,
//     stderr = sqrt(max(S^2, (1/N) sum s_k^2) / N),  S^2 = sum (m_k - mean)^2 / (N - 1),
// i.e. the standard error of the mean of N independent runs from their own spread S, never
// below what their block errors alone give (with 2-3 replicas S itself is uncertain, and may
// come out small by chance). S is kept as "replica_sd". Profiles (concentration, velocity)
// pool point by point alike. Other numbers: "cost" sums over the replicas, "quality" keeps the
// worst (largest drift, fewest blocks, trusted only if all are), the rest their mean (equal
// values stay as they are).
#include <nlohmann/json.hpp>
#include <string>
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

/// The point a run belongs to: its case without the seed, with the hematocrit and cell count it
/// reached. Runs with equal keys are replicas of one point.
std::string point_key(const nlohmann::json& average);

/// One record per point (case without its seed, hematocrit and cell count), in the order of each point's
/// first run; "seeds" lists the placement seeds pooled (case.seed is removed: the point is all
/// of them). A point with one run keeps its values, errors included. Two runs of one point with
/// the same seed throw std::invalid_argument.
std::vector<nlohmann::json> pool_replicas(const std::vector<nlohmann::json>& averages);

}  // namespace rbc::analysis
