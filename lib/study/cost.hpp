#pragma once
// What a profile's studies cost and how far they are: per study, its runs, how many have
// finished, the CPU and run time their avg.json recorded, and what the rest will take; then the
// profile with each run counted once (studies share runs, scene for scene). rbc-archive tally
// writes it as a Markdown table, for `make progress` while the runs are under way and for the
// report of `make validate`.
#include <optional>
#include <string>
#include <vector>

#include "results/average.hpp"
#include "units/scene.hpp"

namespace rbc::study {

/// A figure's panel: the flow, the capillary number and the viscosity contrast of a run.
struct Panel {
  std::string flow;
  double capillary = 0;
  double viscosity_contrast = 0;
  auto operator<=>(const Panel&) const = default;
};

struct CaseCost {
  std::string name;                   ///< the case's folder name: shared runs carry the same one
  bool finished = false;              ///< its avg.json exists (in runs/ or the archive)
  std::optional<results::Cost> cost;  ///< what it recorded; nullopt if unfinished or not recorded
  bool stopped = false;               ///< it stopped on a guard (its raw.h5.failed says where and why)
  std::string point;                  ///< its scene but for the placement seed (empty: unknown)
  std::string numerics;               ///< its scene but for the physics it sweeps (empty: unknown)
  std::string numerics_at_re1;        ///< those numerics at Re = 1 with the default springs (empty: unknown)
  double reynolds = 0;                ///< its Re (0: unknown)
  std::optional<Panel> panel;         ///< nullopt: unknown
};

/// A run's keys for the estimate of what it will cost: `point`, its scene but for the placement
/// seed (its seeds are one another's estimates); `numerics`, that point without the physics the
/// studies sweep (hematocrit and cell count, viscosity contrast, capillary number, adhesion
/// energy), leaving what sets a run's steps: resolution, Reynolds number, run length;
/// `numerics_at_re1`, those numerics at Re = 1 and the default springs (which a profile may
/// stiffen, lowering Re with them): at a fixed resolution a strain unit takes steps as 1/Re.
struct RunKeys {
  std::string point, numerics, numerics_at_re1;
  double reynolds = 0;
  Panel panel;
};
RunKeys run_keys(units::Scene scene);

struct StudyRuns {
  std::string study;
  std::vector<CaseCost> cases;
};

struct CostTally {
  std::size_t runs = 0, finished = 0, recorded = 0, stopped = 0;
  double cpu_seconds = 0, wall_seconds = 0, lattice_updates = 0;
  double longest_wall_seconds = 0;
  std::string longest_case;  ///< empty if no run recorded its cost
  /// CPU seconds the unfinished runs will take (a run stopped on a guard is left out: rerun as
  /// it is, it would stop again): each the mean of its point's finished seeds in
  /// `known`, else the median of the finished runs there with its numerics (resolution,
  /// Reynolds number, run length: what sets a run's steps), else the median over those at any
  /// Re of their CPU seconds times their Re, over its Re, else the median of the cases'
  /// finished runs; `unestimated` where none exists.
  double cpu_seconds_to_go = 0;
  std::size_t estimated_from_the_median = 0, unestimated = 0;
};

/// The cases' tally, the unfinished ones estimated from the finished runs of `known` (a case
/// listed twice counts once).
CostTally tally(const std::vector<CaseCost>& cases, const std::vector<CaseCost>& known);

/// "# Cost of profile P", one row a study, the row of every run once, and a line on what the
/// numbers mean; then every run once by panel (flow, Ca, lambda), whose rows add up to it.
/// Throws std::invalid_argument for a study without runs or named twice.
std::string cost_table(const std::string& profile, const std::vector<StudyRuns>& studies);

}  // namespace rbc::study
