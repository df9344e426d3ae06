#pragma once
// Pooling replicas: the averages of runs that differ only in the placement seed (study/study.hpp,
// "replicated") become one record per point, read by the fits, the curves and the claims in
// place of single runs.
//
// One run is one realisation of the cells' arrangement; its block-averaging error covers the
// fluctuations about that arrangement but not the arrangement itself, whose run-to-run spread
// is several times larger (docs/accuracy.md). Each estimate pools by analysis::pool_estimate
// (the standard error of the mean of N runs from their own spread, never below their block
// errors), its spread kept as replica_sd; profiles pool point by point alike. The cost sums
// over the replicas (threads: their mean), the quality keeps the worst (largest drift, fewest
// blocks, trusted only if all are), other numbers their mean, texts the first run's.
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

/// The point a run belongs to: its case without the seed, with the hematocrit and cell count it
/// reached. Runs with equal keys are replicas of one point.
std::string point_key(const Average& a);

/// One record per point, in the order of each point's first run, with `seeds` the placement
/// seeds pooled and case_.seed 0 (the point is all of them). A point of one run keeps its
/// values, errors included. Two runs of one point with the same seed throw
/// std::invalid_argument (the same run given twice would pass for replicas that agree).
std::vector<Average> pool_replicas(const std::vector<Average>& runs);

/// The degrees of freedom a record's errors rest on: N - 1 for a point pooled over N >= 2 seeds
/// (their sample spread), infinity for one run (its block error is taken as known).
double error_dof(const Average& a);

}  // namespace rbc::results
