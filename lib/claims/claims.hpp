#pragma once
// The seed's ten claims judged on our fits and averages. Each verdict is a measurement that the
// data could have refused: "reproduced", "not reproduced", "not resolved" (the intervals allow
// either, or the effect is smaller than the profile's measured resolution bias: "not resolved
// at this resolution"), or "no verdict" (runs too short to have a steady state). Every interval
// and test is two-sided at claims::confidence with Student's t over the seeds
// (claims/significance.hpp); the thresholds come from the criteria file (claims/criteria.hpp),
// and each criterion's text is written from them.
#include <string>
#include <vector>

#include "analysis/resolution_bias.hpp"
#include "claims/criteria.hpp"
#include "results/average.hpp"
#include "results/optimum_fit.hpp"
#include "results/seed_ask.hpp"

namespace rbc::claims {

struct Evidence {
  // A fit not made has no groups: its claims come out "not resolved".
  results::OptimumFit flux_fit;      ///< rbc-fit hematocrit of study flux-hematocrit (lambda = 1)
  results::OptimumFit adhesion_fit;  ///< rbc-fit adhesion of that fit
  results::OptimumFit viscosity_fit; ///< rbc-fit viscosity of the flux-hematocrit averages
  results::OptimumFit lambda10_fit;  ///< rbc-fit hematocrit of study flux-hematocrit-lambda10
  std::vector<results::Average> flux_runs;      ///< averages of flux-hematocrit
  std::vector<results::Average> lambda10_runs;  ///< averages of flux-hematocrit-lambda10
  std::vector<results::Average> dense_runs;     ///< averages of concentration-dense (phi = 0.46, Ca = 25)
  std::vector<results::Average> capillary_runs; ///< averages of viscosity-capillary (phi = 0.4)
  // The runs of those studies still to finish (make verdicts): case and achieved phi alone
  // (run/pending_runs.hpp). A point only they would give is "still to come": a verdict does not
  // read "reproduced" while one it needs is, nor anything its choice of extremes would change.
  std::vector<results::Average> flux_pending, lambda10_pending, dense_pending, capillary_pending;
  analysis::ResolutionBias bias;              ///< the profile's (study/profile_accuracy.hpp)
  Criteria criteria;                          ///< the numbers the claims are judged by (study/seed/claims.toml)
};

enum class Outcome { reproduced, not_reproduced, not_resolved, no_verdict };

struct Verdict {
  int claim = 0;
  std::string seed_says;     ///< the seed's words and numbers
  std::string measured;      ///< ours, with intervals
  std::string criterion;     ///< written from the constants the judging uses
  Outcome outcome = Outcome::not_resolved;
  std::string qualifier;     ///< e.g. "at this resolution" (appended to the verdict)
  std::string would_change;  ///< what would change it, with the number
  /// Where more seeds would show the effect it turns on, if it stayed as measured: the seeds
  /// its points would need (none unless it is not resolved for want of seeds).
  std::vector<results::SeedAsk> asks;
  /// "reproduced", "not reproduced", "not resolved[ <qualifier>]" or "no verdict".
  std::string verdict() const;
};

std::vector<Verdict> check_claims(const Evidence& e);

/// The verdicts' asks, one per point: the most seeds any claim asks of it (and that claim).
std::vector<results::SeedAsk> seed_asks(const std::vector<Verdict>& verdicts);

/// The verdicts as a Markdown table (figures/validation.md) under `title` (by default "The
/// seed's claims at profile `<profile>`"), with the level and the bias it allowed for.
std::string markdown(const std::vector<Verdict>& verdicts, const std::string& profile,
                     const analysis::ResolutionBias& bias, const Criteria& criteria, const std::string& title = "");

}  // namespace rbc::claims
