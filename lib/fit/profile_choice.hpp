#pragma once
// Choosing a profile by measurement (`make study-profile-choice`, study/profile-choice.toml): runs of
// candidate numerics -- the resolution R0, the Reynolds number, tau_out, the membrane
// stiffnesses, together -- at a few physical points (the study's centre and corners), each
// compared with the reference numerics' run at the same point and placement seed:
//   change = (candidate - reference) / reference   for Qc/Q0 and [eta],
// with the two runs' block errors combined. The reference is the finest numerics present: the
// largest R0, then the smallest Re, then the smallest tau_out (units of the comparison:
// docs/accuracy.md, "Choosing the profiles").
//
// A change is within a tolerance when |change| + z sigma <= tolerance, outside when
// |change| - z sigma > tolerance, and not resolved otherwise (z = 2). A candidate meets the
// accuracy when every reference point has a finished run of it within both tolerances; it
// fails when one of its runs failed (stopped on a guard) or lies outside; otherwise its verdict
// is not resolved. Its cost is the CPU seconds per strain unit over its points, against the
// reference's and against a baseline's (the profile a study is costed at today).
#include <optional>
#include <string>
#include <vector>

#include "analysis/estimate.hpp"

namespace rbc::fit {

/// The physics of a run: what the numerics must not change.
struct PhysicalPoint {
  double capillary = 0;
  double viscosity_contrast = 0;
  double adhesion_energy = 0;
  double hematocrit = 0;  ///< as asked (the scene's), not as placed
  long seed = 1;
  auto operator<=>(const PhysicalPoint&) const = default;
};

/// The numerical knobs that set a strain unit's cost and a run's accuracy.
struct Numerics {
  double radius_lattice = 0;
  double reynolds = 0;
  double tau_out = 0;
  double stretching = 0;  ///< k_l in units of the membrane force scale
  double area = 0;        ///< k_s likewise
  std::string collision;
  std::string kernel;
  double length = 0;      ///< L / W
  auto operator<=>(const Numerics&) const = default;
};

/// One run as the comparison reads it: finished (its averages) or failed (its reason).
struct ChoiceRun {
  std::string name;  ///< the case directory's name
  PhysicalPoint point;
  Numerics numerics;
  std::optional<std::string> failure;  ///< set when the run stopped on a guard
  analysis::Estimate flux_ratio, viscosity;  ///< Qc/Q0 and [eta] (finished runs)
  double strain = 0;       ///< strain units run
  double cpu_seconds = 0;
  double area_drift = 0, perimeter_drift = 0, max_mach = 0;
};

enum class Within { within, outside, not_resolved };

struct Tolerances {
  double flux_ratio = 0.03;
  double viscosity = 0.10;
  double z = 2.0;
};

/// A candidate at one reference point.
struct PointComparison {
  PhysicalPoint point;
  std::optional<std::string> failure;            ///< the candidate's run failed here
  bool missing = false;                          ///< no run of the candidate here
  bool has_reference = false;                    ///< a reference point (else stability only)
  analysis::Estimate flux_change, viscosity_change;  ///< relative, finished runs only
  Within flux = Within::not_resolved, viscosity = Within::not_resolved;
  double cpu_per_strain = 0;
  double area_drift = 0, perimeter_drift = 0, max_mach = 0;
};

enum class Verdict { meets, fails, not_resolved };

struct CandidateResult {
  Numerics numerics;
  std::vector<PointComparison> points;  ///< in the order of ProfileChoice::points
  Verdict verdict = Verdict::not_resolved;
  std::string why;                      ///< one line: what decided the verdict
  double cpu_per_strain = 0;            ///< mean over its finished points
  /// Mean over the points both ran of (this cpu per strain) / (theirs); 0 where none shared.
  double cost_vs_reference = 0, cost_vs_baseline = 0;
  double largest_flux_change = 0, largest_viscosity_change = 0;  ///< |change|, finished points
  int compared = 0;  ///< reference points where it finished (the largest changes are over these)
};

struct ProfileChoice {
  Numerics reference;
  std::optional<Numerics> baseline;
  std::vector<PhysicalPoint> points;  ///< where the reference finished
  /// Reference runs that failed: no comparison there.
  std::vector<std::string> reference_failures;
  Tolerances tolerances;
  std::vector<CandidateResult> candidates;  ///< cheapest first (cpu per strain)
};

/// Compares every candidate with the reference. `baseline`, when given and present, is the
/// numerics the costs are also stated against. Throws std::invalid_argument when the runs hold
/// no finished reference run.
ProfileChoice compare_candidates(const std::vector<ChoiceRun>& runs, const Tolerances& tolerances,
                                 const std::optional<Numerics>& baseline = std::nullopt);

/// The finest numerics among the runs (largest R0, then smallest Re, then smallest tau_out,
/// then the stiffest membrane).
Numerics finest_numerics(const std::vector<ChoiceRun>& runs);

/// Classifies a relative change against a tolerance at z standard errors.
Within classify(const analysis::Estimate& change, double tolerance, double z);

}  // namespace rbc::fit
