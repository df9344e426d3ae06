#include "results/seed_ask_file.hpp"

#include <stdexcept>

#include "io/json_file.hpp"
#include "results/average_file.hpp"
#include "results/json_reader.hpp"

namespace rbc::results {

nlohmann::json to_json(const std::vector<SeedAsk>& asks) {
  json list = json::array();
  for (const SeedAsk& a : asks)
    list.push_back({{"case", to_json(a.point)}, {"hematocrit", a.hematocrit}, {"seeds", a.seeds}, {"claim", a.claim}});
  return {{"schema", seed_ask_schema}, {"asks", list}};
}

std::vector<SeedAsk> seed_asks_from_json(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object() || !j.contains("asks") || !j["asks"].is_array())
    throw std::invalid_argument(origin + ": not a seed-ask file (rbc-validate --asks: {\"asks\": [...]})");
  Reader(j, origin, "seed-ask file").require_schema(seed_ask_schema, "rbc-validate");
  std::vector<SeedAsk> out;
  for (std::size_t i = 0; i < j["asks"].size(); ++i) {
    const Reader a(j["asks"][i], origin, "seed-ask file", fmt::format("asks.{}.", i));
    SeedAsk ask{read_case(a.at("case"), std::nullopt, std::nullopt), a.number("hematocrit"),
                static_cast<int>(a.integer("seeds")), static_cast<int>(a.integer("claim"))};
    if (ask.seeds < 2) throw std::invalid_argument(fmt::format("{}: seed-ask file key \"asks.{}.seeds\" is below 2", origin, i));
    out.push_back(ask);
  }
  return out;
}

std::vector<SeedAsk> read_seed_asks(const std::string& path) { return seed_asks_from_json(io::read_json_file(path), path); }

}  // namespace rbc::results
