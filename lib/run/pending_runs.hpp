#pragma once
// Runs a study declares that have not finished, as make verdicts hands them to the fits and the
// judge: their scene files beside the finished runs' averages. Each becomes the average it will
// be keyed as (its case, achieved hematocrit, cell count and flow; no observables), so that a
// fit or a claim can tell which of its points are still to come (fit/optima.hpp,
// claims/claims.hpp).
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::run {

/// A run's inputs split: avg.json files read as averages, scene files (*.toml) as runs still to
/// finish. A scene is validated and derived as rbc-init would, its errors named by its path.
struct RunInputs {
  std::vector<results::Average> finished;
  std::vector<results::Average> pending;
};
RunInputs read_run_inputs(const std::vector<std::string>& paths);

}  // namespace rbc::run
