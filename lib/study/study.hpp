#pragma once
// A study (study/<figure>.toml) names a sweep; a profile (study/profiles/<p>.toml) sets the
// numerics and run length. Expanding the two gives one scene per case:
//     defaults  <-  study [base]  <-  profile  <-  study [pinned]  <-  one point of [sweep]
// A profile overrides the study's base (it decides cost); [pinned] holds the few keys a figure's
// physics cannot do without whatever the profile (e.g. the resolution at which a lambda = 10
// cell tumbles at all); a sweep point overrides everything.
// Study file:
//     [study]  name = "...", description = "..."
//     [base.<section>]  key = value ...         (scene keys)
//     [pinned.<section>]  key = value ...       (scene keys, over the profile)
//     [sweep]  "<section>.<key>" = [v1, v2, ...] (cartesian product over all listed keys)
//   or several [[sweep]] groups: the union of their products (cases named alike kept once)
// A figure that plots runs of another study names them instead of repeating its sweep:
//     [study]  name = "...", description = "...", cases_of = "<other study's name>"
//     [select] "<section>.<key>" = [v1, v2, ...]  (optional: the cases with one of these values)
// The other study is study/<cases_of>.toml beside this file, expanded under the same profile;
// its cases keep their directories (a directory is named by the parameters), so no run is
// repeated.
#include <string>
#include <vector>

#include "units/scene.hpp"

namespace rbc::study {

struct Case {
  std::string name;        ///< directory name, derived from the parameters (see case_name)
  units::Scene scene;
  std::string scene_text;  ///< canonical TOML (units::to_toml)
};

struct Study {
  std::string name;
  std::string description;
  std::vector<Case> cases;
};

/// Expands a study under a profile; throws std::invalid_argument with a one-line reason.
Study expand(const std::string& study_path, const std::string& profile_path);

/// A case's directory name: Ca, lambda, eps_bar and phi (or the cell count) always, then every
/// other scene key whose value differs from `reference` (the profile applied to the defaults),
/// so distinct physics never shares a directory.
std::string case_name(const units::Scene& scene, const units::Scene& reference);

}  // namespace rbc::study
