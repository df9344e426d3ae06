#pragma once
// The judge's seed asks (rbc-validate --asks) <-> results::SeedAsk: the one place their keys
// are named; a file of another schema version, or lacking a key, is refused in one line.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/seed_ask.hpp"

namespace rbc::results {

inline constexpr int seed_ask_schema = 1;

nlohmann::json to_json(const std::vector<SeedAsk>& asks);
std::vector<SeedAsk> seed_asks_from_json(const nlohmann::json& j, const std::string& origin);
std::vector<SeedAsk> read_seed_asks(const std::string& path);

}  // namespace rbc::results
