#pragma once
// A file of a run that cannot be read (cut short by a crash, or damaged) is remade by Make from
// the stage before it once it is gone: the refusal says so.
#include <filesystem>
#include <string>

namespace rbc::io {

/// "; delete it and rerun make to remake it" for a file inside a runs/ tree that exists; else "".
inline std::string remake_hint(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return "";
  for (const fs::path& part : fs::absolute(path, ec).parent_path())
    if (part == "runs") return "; delete it and rerun make to remake it";
  return "";
}

/// Runs fn(); a std::invalid_argument it throws gets remake_hint(path) appended.
template <class Fn>
auto with_remake_hint(const std::string& path, Fn&& fn) {
  try {
    return fn();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + remake_hint(path));
  }
}

}  // namespace rbc::io
