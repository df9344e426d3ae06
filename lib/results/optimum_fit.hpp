#pragma once
// The seed's fitted optima (fit/optima.hpp) as types: one group per set of runs that differ only
// in the fitted variable, with its pooled data points, the fitted polynomial and, for an
// interior extreme, where it lies and its value. results/optimum_fit_file.hpp reads and writes
// them. Beside the fitted extreme, where the data put theirs (fit/data_extreme.hpp): the claims
// and the seed's Fig. 5 read that one where a peak is sharper than the model.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

enum class OptimumKind {
  optimal_hematocrit,  ///< Qc/Q0 against phi, per (Ca, eps_bar, lambda, numerics)
  optimal_adhesion,    ///< max Qc/Q0 against eps_bar, per (Ca, lambda, numerics)
  minimal_viscosity,   ///< [eta] against eps_bar, per (Ca, lambda, phi, numerics)
};

/// What a group's runs share: their case without the seed. The eps_bar fits span adhesion_energy
/// and reynolds (Re is lowered where strong adhesion stiffens the membrane); the viscosity fit
/// fixes the achieved hematocrit instead (to 0.001).
struct GroupCase {
  Case case_;
  bool spans_adhesion = false;
  std::optional<double> hematocrit;
};

/// A pooled point of the group's data: x is phi or eps_bar, y the fitted observable.
struct FitPoint {
  double x = 0;
  double y = 0;
  double stderr_ = 0;
  std::vector<long> seeds;           ///< placement seeds pooled (points made of averages)
  std::optional<double> replica_sd;  ///< their spread, with two seeds or more
  /// Degrees of freedom of stderr_: N - 1 for N seeds pooled, the source fit's for a point that
  /// is another fit's value; infinite for one run (its block error is taken as known).
  double dof = std::numeric_limits<double>::infinity();
};

struct FitGroup {
  GroupCase key;
  std::vector<FitPoint> data;        ///< ascending x
  std::string shape;                 ///< "interior", "rising", "falling" or "too few points"
  std::vector<double> coefficients;  ///< in powers of x (or ln x); empty with too few points
  std::optional<double> chi2_per_dof;
  std::optional<Estimate> star;      ///< where an interior extreme lies (phi* or eps_bar*)
  std::optional<Estimate> extreme;   ///< the observable there
  /// Degrees of freedom of star's error (fit/optima.cpp: Welch-Satterthwaite over the points'
  /// shares, capped by the residual dof where misfit scales it) and of extreme's (its least sure
  /// point's).
  double star_dof = std::numeric_limits<double>::infinity();
  double extreme_dof = std::numeric_limits<double>::infinity();
  /// Where the data put the extreme and the observable there, with their errors' dof
  /// (fit/data_extreme.hpp): absent with fewer than three points or where an end point is the
  /// extreme.
  std::optional<Estimate> data_star, data_extreme;
  double data_star_dof = std::numeric_limits<double>::infinity();
  double data_extreme_dof = std::numeric_limits<double>::infinity();
};

/// What rbc-fit records of the command that made a file.
struct FitProvenance {
  std::string version;
  std::string command;
  std::string date;
};

/// A group left out of a fit because its data do not cover the fitted variable yet: runs still
/// to finish at some of its values (make verdicts), or data stopping short of the fit's widest
/// range (a run stopped on a guard). An optimum or a monotonic run inside a cut range is not
/// the one asked about.
struct IncompleteGroup {
  GroupCase key;
  std::string why;  ///< e.g. "phi 0.1-0.3 of 0.1-0.46", "pending at phi 0.35, 0.4", "one seed so far at phi 0.1"
};

struct OptimumFit {
  OptimumKind kind = OptimumKind::optimal_hematocrit;
  std::string model;
  std::vector<FitGroup> groups;
  std::vector<IncompleteGroup> incomplete;
  std::vector<std::string> inputs;
  FitProvenance provenance;
};

}  // namespace rbc::results
