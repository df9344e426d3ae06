#pragma once
// The results archive: results/<profile>/<case>/ in git holds a finished case's avg.json and
// the scene that made it, so that figures and claims outlive the machine that ran them. Every
// average carries its provenance: the code that simulated and averaged it, a digest of its
// scene, and the results version. A change that alters any number an average holds bumps
// results_version; an archived average of another version, or of another scene, is refused
// (stale), never mixed in.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rbc::io {

/// Bumped by every change that alters the numbers of an avg.json.
inline constexpr int results_version = 1;

/// FNV-1a (64 bit) of a scene's text, in hex: stable across machines and compilers.
std::string scene_digest(const std::string& scene_text);


/// Throws std::invalid_argument with a one-line reason, naming `where`, unless the archived
/// average was made by this results version from this scene.
void check_archived(const nlohmann::json& archived, const std::string& scene_text, const std::string& where);

/// The fields of two averages that differ, "cost" and "provenance" aside, as dotted paths
/// (empty: equal to the last bit).
std::vector<std::string> differing_fields(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace rbc::io
