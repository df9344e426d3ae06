#pragma once
// From a raw run to its time averages (results/average.hpp, docs/design.md): detect the steady state,
// block-average each observable over it, normalise by the cell-free channel.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/run_files.hpp"
#include "results/average.hpp"

namespace rbc::run {

struct AverageOptions {
  std::optional<double> steady_from;  ///< strain; overrides the detected start of the steady state
};

results::Average average(const io::RawSeries& raw, const AverageOptions& options);

/// The case a scene's runs are averaged as (its seed included), from its lattice parameters:
/// what a run not yet made will be keyed as (run/pending_runs.hpp).
results::Case case_of(const units::Scene& scene, const units::LatticeParameters& p);

/// Blocks of the blocking plateau needed before a run may stop on its error: fewer mean the
/// steady part is not yet many correlation times long and the error is underestimated.
inline constexpr long min_stopping_blocks = 16;

/// The relative standard error of flux_ratio = phi <v_c> / ubar0 that rbc-average would report
/// for these series (mean fluid velocity and mean cell velocity per output row): the same
/// steady-state rule and block averaging. Infinite while the error cannot be trusted: fewer
/// than 8 min_stopping_blocks steady rows, or fewer than min_stopping_blocks blocks at the
/// blocking plateau.
double flux_ratio_relative_error(std::span<const double> mean_velocity,
                                 std::span<const double> cell_velocity);

}  // namespace rbc::run
