#pragma once
// One run's time averages (avg.json), or one point's pooled over its placement seeds
// (results/pool.hpp), as types. results/average_file.hpp is the one place that reads and writes
// them; every later stage (fits, claims, figures, top-ups, the report) uses these fields.
// Normalisations are docs/design.md's: Qc/Q0 = phi <v_c> / ubar0, [eta] = (eta_eff/eta0 - 1)/phi,
// velocities per ubar0, profiles across the channel in y / W.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rbc::results {

/// The layout version of avg.json. A file of another version is refused; a file without the
/// key has the layout of version 1 (it was written before the key existed).
inline constexpr int average_schema = 1;

/// A time average and its standard error; pooled over seeds, also their spread.
struct Estimate {
  double mean = 0;
  double stderr_ = 0;
  std::optional<double> replica_sd;  ///< sample sd of the seeds' means (pooled points only)
};

/// The scene parameters a run is identified by (its point: all but the seed).
struct Case {
  double capillary = 0;
  double viscosity_contrast = 1;
  double adhesion_energy = 0;  ///< eps_bar
  double reynolds = 0;
  double radius_lattice = 0;  ///< R0 in lattice units
  long width = 0;             ///< W in lattice units
  long length = 0;            ///< L in lattice units
  std::string collision;
  std::string kernel;
  double tau_out = 0;
  long seed = 1;      ///< the placement seed; 0 in a pooled point (see Average::seeds)
  double strain = 0;  ///< the run length asked for
  bool operator==(const Case&) const = default;
};

/// A profile across the channel: y / W at cell centres, the value and its standard error.
struct Profile {
  std::vector<double> y;
  std::vector<double> value;  ///< phi (concentration) or u_x / u_m (velocity)
  std::vector<double> stderr_;
};

/// The steady part's two halves: whether the aggregates reached a plateau.
struct Halves {
  std::array<double, 2> from_strain{};
  std::array<double, 2> mean_cluster_size{};
  std::array<double, 2> breakups_per_strain{};
};

/// Aggregates: membranes within threshold_sigma sigma (observe/clusters.hpp).
struct Aggregation {
  std::optional<Estimate> clusters;
  std::optional<Estimate> mean_cluster_size;
  std::optional<Estimate> aggregated_fraction;
  std::optional<double> breakups_per_strain;  ///< over the steady part
  double threshold_sigma = 0;
  std::optional<Halves> halves;
};

/// Single-cell dynamics averaged over cells (rates per strain unit).
struct Dynamics {
  Estimate inclination;     ///< folded long-axis angle (tank-treading)
  double angle_rate = 0;    ///< of the long axis: comparable to membrane_rate when tumbling
  double membrane_rate = 0; ///< of node 0
  Estimate lateral_position;  ///< y_c / W
};

/// The worst of the run: largest drifts and Mach number; the flux error's blocking plateau.
struct Quality {
  double area_drift = 0;
  double perimeter_drift = 0;
  double max_mach = 0;
  double mass_drift = 0;
  long flux_error_blocks = 0;
  bool flux_error_trusted = false;
};

struct Cost {
  double wall_seconds = 0;
  double cpu_seconds = 0;
  double threads = 1;
  double lattice_updates = 0;
  std::string populations;  ///< "double" or "float"; empty if not recorded
};

/// Where the numbers came from (io/archive.hpp): empty strings and version 0 if not recorded.
struct Provenance {
  int results_version = 0;
  std::string simulated_by;
  std::string averaged_by;
  std::string scene_digest;
};

struct Average {
  Case case_;
  double hematocrit = 0;  ///< achieved
  long cells = 0;
  std::string flow;  ///< "channel" or "shear"
  double steady_from = 0;  ///< strain
  long samples = 0;        ///< output rows in the steady part
  double strain = 0;       ///< reached
  std::optional<Cost> cost;
  // Channel observables (absent in shear): the flux ratio, <v_c>/ubar0 and the same flux by
  // counting centroid crossings; absent without cells.
  std::optional<Estimate> flux_ratio;
  std::optional<Estimate> cell_velocity;
  std::optional<Estimate> flux_ratio_crossings;
  std::optional<Estimate> relative_viscosity;    ///< eta_eff / eta0
  std::optional<Estimate> normalized_viscosity;  ///< [eta]
  std::optional<Estimate> suspension_flux;       ///< lattice units
  std::optional<double> cell_free_flux;          ///< lattice units
  std::optional<Dynamics> dynamics;
  Profile concentration_profile;
  Profile velocity_profile;
  Aggregation aggregation;
  Quality quality;
  Provenance provenance;
  /// The placement seeds pooled into a point (results/pool.hpp); empty for a single run.
  std::vector<long> seeds;

  /// Steady strain units averaged over.
  double steady_span() const { return strain - steady_from; }
};

}  // namespace rbc::results
