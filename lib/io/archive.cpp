#include "io/archive.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>

namespace rbc::io {

using nlohmann::json;

std::string scene_digest(const std::string& scene_text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : scene_text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

void check_archived(const json& archived, const std::string& scene_text, const std::string& where) {
  if (!archived.is_object() || !archived.contains("provenance") || !archived["provenance"].contains("results_version"))
    throw std::invalid_argument(where + ": no provenance (an average from before the archive); delete the entry to rerun the case");
  const json& p = archived["provenance"];
  if (p["results_version"] != results_version)
    throw std::invalid_argument(fmt::format("{}: stale, results version {} (this build makes {}); delete the entry to rerun the case",
                                            where, p["results_version"].dump(), results_version));
  if (p.value("scene_digest", "") != scene_digest(scene_text))
    throw std::invalid_argument(where + ": archived for another scene than the one asked for now; delete the entry to rerun the case");
}

namespace {
void compare(const json& a, const json& b, const std::string& path, std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (path.empty() && (k == "cost" || k == "provenance")) continue;
      if (!b.contains(k)) out.push_back(path + k + " (only in the first)");
      else compare(v, b[k], path + k + ".", out);
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k) && !(path.empty() && (k == "cost" || k == "provenance"))) out.push_back(path + k + " (only in the second)");
    return;
  }
  if (a != b) out.push_back(path.empty() ? "(the whole)" : path.substr(0, path.size() - 1));
}
}  // namespace

std::vector<std::string> differing_fields(const json& a, const json& b) {
  std::vector<std::string> out;
  compare(a, b, "", out);
  return out;
}

}  // namespace rbc::io
