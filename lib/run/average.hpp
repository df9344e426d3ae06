#pragma once
// From a raw run to its time averages (avg.json, DESIGN.md sec. 5): detect the steady state,
// block-average each observable over it, normalise by the cell-free channel.
#include <nlohmann/json.hpp>
#include <optional>

#include "io/run_files.hpp"

namespace rbc::run {

struct AverageOptions {
  std::optional<double> steady_from;  ///< strain; overrides the detected start of the steady state
};

nlohmann::json average(const io::RawSeries& raw, const AverageOptions& options);

/// Fields every avg.json has (rbc-plot and rbc-fit refuse files without them).
void check_average(const nlohmann::json& avg, const std::string& origin);

}  // namespace rbc::run
