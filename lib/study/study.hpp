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
// Replicas: a study whose points are averages read as functions of the parameters (fits,
// curves) says `replicated = true` in [study]; the profile's
//     [replicas]  seeds = N          (default 1)
// then runs each of its points N times, with placement seeds s, s + 1, ..., s + N - 1 (s: the
// point's cells.seed, 1 by default). One run is one realisation of the cells' arrangement,
// and the spread of the realisations is 10-15x the block-averaging error of one run
// (docs/accuracy.md); the fits and figures pool the replicas (run/replicas.hpp). A study that
// is not replicated, or takes cases_of one without being replicated itself, gets each point's
// first seed only (a snapshot shows one realisation).
#include <string>
#include <vector>

#include "units/scene.hpp"

namespace rbc::study {

struct Case {
  std::string name;        ///< directory name, derived from the parameters (see case_name)
  units::Scene scene;
  std::string scene_text;  ///< canonical TOML (units::to_toml)
  int replica = 0;         ///< 0 for the point's own seed, k for seed + k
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
