#pragma once
// The seed's ten claims (DESIGN.md sec. 6) checked against our fits and averages. Each verdict
// is computed from the data with the criterion written beside it: "reproduced", "not
// reproduced", or "not resolved" (the data cannot tell at this profile: errors too large, or
// the runs a claim needs are not part of the pipeline yet). Differences are called significant
// beyond two combined standard errors.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rbc::claims {

struct Evidence {
  nlohmann::json flux_fit;        ///< rbc-fit hematocrit of study flux-hematocrit (lambda = 1)
  nlohmann::json adhesion_fit;    ///< rbc-fit adhesion of that fit
  nlohmann::json viscosity_fit;   ///< rbc-fit viscosity of the flux-hematocrit averages
  nlohmann::json lambda10_fit;    ///< rbc-fit hematocrit of study flux-hematocrit-lambda10
  std::vector<nlohmann::json> flux_runs;      ///< avg.json of flux-hematocrit
  std::vector<nlohmann::json> lambda10_runs;  ///< avg.json of flux-hematocrit-lambda10
  std::vector<nlohmann::json> dense_runs;     ///< avg.json of concentration-dense (phi = 0.46, Ca = 25)
  std::vector<nlohmann::json> capillary_runs; ///< avg.json of viscosity-capillary (phi = 0.4)
};

struct Verdict {
  int claim;
  std::string statement;  ///< the seed's
  std::string measured;   ///< our numbers with errors
  std::string criterion;
  std::string verdict;
};

std::vector<Verdict> check_claims(const Evidence& e);

/// The verdicts as a Markdown table (figures/validation.md), under `title` (by default "The
/// seed's claims at profile `<profile>`").
std::string markdown(const std::vector<Verdict>& verdicts, const std::string& profile, const std::string& title = "");

}  // namespace rbc::claims
