#pragma once
// The run of one case: the time loop, sampling at output intervals, health checks.
#include <vector>

#include <optional>
#include <ostream>
#include <stdexcept>

#include "io/run_files.hpp"

namespace rbc::run {

struct SimulateOptions {
  std::optional<double> strain;        ///< overrides run.strain
  std::optional<double> output_every;  ///< overrides run.output_every
  int threads = 1;
  double progress_every = 5.0;  ///< seconds between progress lines; <= 0: none
};

/// A run that went wrong: says at which step, where and why.
class RunFailure : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the case of `header` from its initial membrane nodes (none without cells), appending
/// one row per output interval and one membrane snapshot per snapshot interval to `raw`.
void simulate(const io::CaseHeader& header, const std::vector<membrane::Vec2>& initial_nodes,
              const SimulateOptions& options, io::RawWriter& raw, std::ostream& log);

/// Mach number at which a run is stopped: far beyond the accepted u_m/cs, something is wrong.
inline constexpr double runaway_mach = 0.3;

}  // namespace rbc::run
