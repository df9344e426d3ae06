#pragma once
// The tradeoff's fit file (rbc-fit tradeoff) <-> results::Tradeoff: the one place its keys are
// named; a file of another schema version or kind, or lacking a key, is refused in one line.
#include <nlohmann/json.hpp>
#include <string>

#include "results/tradeoff.hpp"

namespace rbc::results {

inline constexpr int tradeoff_schema = 1;

nlohmann::json to_json(const Tradeoff& t);
Tradeoff tradeoff_from_json(const nlohmann::json& j, const std::string& origin);
Tradeoff read_tradeoff(const std::string& path);

}  // namespace rbc::results
