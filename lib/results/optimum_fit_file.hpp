#pragma once
// Fit files of the optima (rbc-fit hematocrit | adhesion | viscosity) <-> results::OptimumFit:
// the one place where their keys are named. Reading refuses, in one line naming the file, a
// file of another schema version, of another kind than asked for, or lacking a key.
#include <nlohmann/json.hpp>
#include <string>

#include "results/optimum_fit.hpp"

namespace rbc::results {

/// The layout version of the optima's fit files (a file without the key has version 1's).
inline constexpr int fit_schema = 4;

/// "optimal_hematocrit", ... as the files name the kind.
std::string kind_name(OptimumKind kind);
/// The names of a kind's fitted variable and observable in the files: ("phi", "flux_ratio"),
/// ("adhesion_energy", "max_flux_ratio"), ("adhesion_energy", "normalized_viscosity").
std::pair<std::string, std::string> variable_and_value(OptimumKind kind);

nlohmann::json to_json(const OptimumFit& fit);
/// The group's case as the files write it (the key groups are formed by).
nlohmann::json to_json(const GroupCase& key);
/// The group's name as verdicts write it: "Ca 9, lambda 1, eps_bar 158"; a group spanning
/// eps_bar leaves it out and names phi where it fixes it ("Ca 25, lambda 1, phi 0.46").
std::string group_name(const GroupCase& key);
OptimumFit optimum_fit_from_json(const nlohmann::json& j, const std::string& origin);
/// Reads a fit file; refuses one of another kind than `kind`.
OptimumFit read_optimum_fit(const std::string& path, OptimumKind kind);
/// A numeric parameter of a group's case by its avg.json name (results::parameter), absent where
/// the fit spans it (adhesion_energy and reynolds of the eps_bar fits; the hematocrit unless fixed).
std::optional<double> parameter(const GroupCase& key, const std::string& name);

/// Whether a fit document (an object with "fit") is one of the optima.
bool is_optimum_fit(const nlohmann::json& j);

}  // namespace rbc::results
