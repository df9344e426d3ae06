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
// A study that adds points to another study's names it and sweeps only what it adds:
//     [study]  name = "...", description = "...", extends = "<other study's name>"
//     [base.<section>] ..., [[sweep]] ...       (as above; the other's [base] is not inherited)
// Its cases are the other study's, as that study runs them (same scenes, same directories),
// then the points of its own sweep that are not among them.
// Replicas: a study whose points are averages read as functions of the parameters (fits,
// curves) says `replicated = true` in [study]; the profile's
//     [replicas]  seeds = N          (default 1)
// then runs each of its points N times, with placement seeds s, s + 1, ..., s + N - 1 (s: the
// point's cells.seed, 1 by default). One run is one realisation of the cells' arrangement,
// and the spread of the realisations is far larger than the block-averaging error of one run
// (docs/accuracy.md); the fits and figures pool the replicas (run/replicas.hpp). A study that
// is not replicated, or takes cases_of one without being replicated itself, gets each point's
// first seed only (a snapshot shows one realisation). A replicated study may ask for more:
//     [study]  seeds = N             (at least N per point; the profile's if that is more)
// Top-up: where a point's seeds disagree, more of them (study/top_up.hpp). The profile bounds it,
//     [replicas]  seeds = N, max_seeds = M, target_error = e
// and runs/<profile>/seeds.json (written by `rbc-study --top-up`, read through `extra`) names
// the points that run more than N seeds, never more than M.
#include <map>
#include <string>
#include <vector>

#include "units/scene.hpp"

namespace rbc::study {

struct Case {
  std::string name;        ///< directory name, derived from the parameters (see case_name)
  units::Scene scene;
  std::string scene_text;  ///< canonical TOML (units::to_toml)
  int replica = 0;         ///< 0 for the point's own seed, k for seed + k
  std::string point;       ///< the name of the point's first-seed case (its own for replica 0)
};

/// The profile's [replicas]: every point's seeds, and the bounds of a top-up (max_seeds equal
/// to seeds: none).
struct Replicas {
  int seeds = 1;
  int max_seeds = 1;
  double target_error = 0;  ///< pooled relative standard error of Qc/Q0 a top-up aims at
};

struct Study {
  std::string name;
  std::string description;
  bool replicated = false;  ///< runs every point with the profile's seeds (else the first only)
  Replicas replicas;
  std::vector<Case> cases;
};

/// Seeds of the points that run more than the profile's: point name -> seeds.
using ExtraSeeds = std::map<std::string, int>;

/// Expands a study under a profile; a replicated study's point named in `extra` runs that many
/// seeds (at least the profile's, at most its max_seeds). Throws std::invalid_argument with a
/// one-line reason.
Study expand(const std::string& study_path, const std::string& profile_path,
             const ExtraSeeds& extra = {});

/// A case's directory name: Ca, lambda, eps_bar and phi (or the cell count) always, then every
/// other scene key whose value differs from `reference` (the profile applied to the defaults),
/// so distinct physics never shares a directory.
std::string case_name(const units::Scene& scene, const units::Scene& reference);

}  // namespace rbc::study
