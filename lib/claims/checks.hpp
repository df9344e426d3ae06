#pragma once
// The ten checks, one function a claim, over the evidence as given (runs one per seed) and
// pooled (one record per point). Internal to the claims layer.
#include <string>

#include "claims/claims.hpp"

namespace rbc::claims {

struct Judged {
  const Evidence& runs;  ///< the runs as given: one per seed
  Evidence pooled;       ///< the same with each point's seeds pooled (results::pool_replicas)
};

Verdict optimal_hematocrit_exists(const Judged& j);      // claim 1
Verdict optimal_hematocrit_moves(const Judged& j);       // claim 2
Verdict optimal_adhesion_exists(const Judged& j);        // claim 3
Verdict adhesion_lifts_flux(const Judged& j);            // claim 4
Verdict adhesion_lowers_then_raises_viscosity(const Judged& j);  // claim 5
Verdict dense_viscosity_minimum(const Judged& j);        // claim 6
Verdict shear_thinning(const Judged& j);                 // claim 7
Verdict lambda_ten_aggregates_persist(const Judged& j);  // claim 8
Verdict concentration_peaks(const Judged& j);            // claim 9
Verdict reversible_aggregation(const Judged& j);         // claim 10

/// A verdict of "not resolved" for lack of data.
Verdict missing(int claim, const std::string& seed_says, const std::string& what);

/// The resolution-bias gate: " at this resolution" and the reason, for a relative effect that
/// the bias range's width could make on its own (a difference between cases of one profile).
bool within_bias(double relative_effect, const analysis::BiasRange& bias);
std::string bias_text(const char* quantity, const analysis::BiasRange& bias);

/// Asks `seeds` (seeds_needed's projection: nothing for 0, already shown, or -1, never) of a
/// hematocrit group's point at phi = x, of every point of the group, or of a pooled point.
void ask(Verdict& v, const results::FitGroup& group, double x, int seeds);
void ask(Verdict& v, const results::FitGroup& group, int seeds);
void ask(Verdict& v, const results::Average& point, int seeds);

}  // namespace rbc::claims
