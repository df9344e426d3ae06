#pragma once
// The speed-accuracy trade (fit/tradeoff.hpp) as types; results/tradeoff_file.hpp reads and
// writes them.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

/// A numerical knob's value: a number (R0, Re, L/W, tau_out, run length) or a name (kernel, collision).
using KnobValue = std::variant<double, std::string>;
std::string knob_text(const KnobValue& v);  ///< "8", "0.5", "peskin4"

/// The physical case a knob is varied at.
struct TradeoffCase {
  double capillary = 0, viscosity_contrast = 1, adhesion_energy = 0, hematocrit = 0;
  bool operator==(const TradeoffCase&) const = default;
};

/// One run of a knob's series, against the knob's finest value.
struct TradeoffRun {
  KnobValue value;
  std::optional<Estimate> flux_ratio, normalized_viscosity;
  std::optional<Estimate> flux_ratio_change, viscosity_change;  ///< relative, errors combined
  std::optional<double> concentration_difference;                ///< relative L2 of the profiles
  double cpu_seconds_per_strain = 0;
  Quality quality;
  double strain = 0;
};

struct KnobSeries {
  TradeoffCase case_;
  std::string knob;
  std::map<std::string, KnobValue> centre;  ///< every knob's central value
  KnobValue finest;
  std::vector<TradeoffRun> runs;  ///< coarsest first
};

/// The replicas' spread of one observable: their mean, sd and typical block error, relative.
struct ReplicaSpread {
  double mean = 0, relative_sd = 0, relative_stderr = 0;
};

struct ReplicaGroup {
  TradeoffCase case_;
  std::optional<std::string> knob;  ///< absent at the centre
  std::optional<KnobValue> value;
  std::size_t seeds = 0;
  std::optional<ReplicaSpread> flux_ratio, normalized_viscosity;
};

/// The pairs' relative changes: mean, one pair's error, and over two pairs or more sd and the
/// mean's standard error.
struct PairedSummary {
  double mean = 0, pair_stderr = 0;
  std::optional<double> sd, stderr_;
};

struct PairedChange {
  std::string knob;
  KnobValue value, finest;
  std::size_t pairs = 0, cases = 0;
  std::optional<PairedSummary> flux_ratio_change, viscosity_change;
};

struct Tradeoff {
  std::string model;
  std::vector<KnobSeries> groups;
  std::vector<ReplicaGroup> replicas;
  std::vector<PairedChange> paired;
};

}  // namespace rbc::results
