#pragma once
// Reading the JSON files of the pipeline (avg.json, fits): a file that cannot be opened or is
// not JSON is refused with a one-line reason naming it.
#include <nlohmann/json.hpp>
#include <string>

namespace rbc::io {

/// Throws std::invalid_argument("<path>: ...") on a missing or malformed file.
nlohmann::json read_json_file(const std::string& path);

}  // namespace rbc::io
