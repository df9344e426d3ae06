#pragma once
// The Table 1 fit file (rbc-fit table1) <-> results::TableOneFit: the one place its keys are
// named; another schema version or kind, or a missing key, is refused in one line.
#include <nlohmann/json.hpp>
#include <string>

#include "results/table_one.hpp"

namespace rbc::results {

inline constexpr int table_one_schema = 1;

nlohmann::json to_json(const TableOneFit& t);
TableOneFit table_one_from_json(const nlohmann::json& j, const std::string& origin);
TableOneFit read_table_one(const std::string& path);

}  // namespace rbc::results
