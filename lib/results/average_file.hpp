#pragma once
// avg.json <-> results::Average: the one place where its keys are named. Reading refuses, with
// one line naming the file and the key, a file of another schema version, a missing key or a
// value of the wrong kind; older files of version 1 whose case lacks the run length or the
// seed get the strain they reached and seed 1, so that they group with newer files of their
// point.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

/// Throws std::invalid_argument("<origin>: ...") where the document is not an avg.json.
Average average_from_json(const nlohmann::json& j, const std::string& origin);
nlohmann::json to_json(const Average& a);
/// The case as avg.json writes it (the fits' group keys are made from it).
nlohmann::json to_json(const Case& c);
nlohmann::json to_json(const Estimate& e);
nlohmann::json to_json(const Quality& q);

/// A numeric case parameter by its avg.json name, or "hematocrit" for the achieved one
/// (std::invalid_argument for another name): for figures whose axes a study names.
double parameter(const Average& a, const std::string& name);
/// A channel estimate by its avg.json name (flux_ratio, cell_velocity, relative_viscosity,
/// normalized_viscosity, flux_ratio_crossings, suspension_flux; std::invalid_argument else).
const std::optional<Estimate>& estimate_named(const Average& a, const std::string& name);

/// Reads and checks one avg.json (io::read_json_file's refusals, then average_from_json's).
Average read_average(const std::string& path);
std::vector<Average> read_averages(const std::vector<std::string>& paths);
/// Writes an avg.json whole or not at all (io::OutputFile); refuses to replace one unless asked.
void write_average(const Average& a, const std::string& path, bool overwrite);

}  // namespace rbc::results
