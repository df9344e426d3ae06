#pragma once
// The run of one case: the time loop, sampling at output intervals, health checks.
#include <cstdint>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "io/run_files.hpp"

namespace rbc::run {

struct SimulateOptions {
  std::optional<double> strain;        ///< overrides run.strain
  std::optional<double> output_every;  ///< overrides run.output_every
  std::optional<double> target_error;  ///< overrides run.target_error
  std::optional<double> min_strain;    ///< overrides run.min_strain
  int threads = 1;
  double progress_every = 5.0;  ///< seconds between progress lines; <= 0: none
};

/// A run that went wrong: says at which step, where and why.
class RunFailure : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the case of `header` from its initial membrane nodes (none without cells), appending
/// one row per output interval and one membrane snapshot per snapshot interval to `raw`; with a
/// target error, stops at the first output from min_strain on at which flux_ratio's relative
/// standard error (run::flux_ratio_relative_error) is at most the target, else at the strain.
/// Returns the strain reached.
double simulate(const io::CaseHeader& header, const std::vector<membrane::Vec2>& initial_nodes,
              const SimulateOptions& options, io::RawWriter& raw, std::ostream& log);

/// Instants per output interval over which the flux and the profiles are averaged.
inline constexpr std::int64_t profile_samples = 10;

/// Mach number at which a run is stopped: far beyond the accepted u_m/cs, something is wrong.
inline constexpr double runaway_mach = 0.3;

}  // namespace rbc::run
