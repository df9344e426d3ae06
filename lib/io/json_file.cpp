#include "io/json_file.hpp"

#include "io/remake_hint.hpp"

#include <fstream>
#include <stdexcept>

namespace rbc::io {

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not JSON (" + e.what() + ")" + remake_hint(path));
  }
}

}  // namespace rbc::io
