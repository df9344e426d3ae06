#pragma once
// The numbers the claims are judged by: the seed's own (its words and figures), the tolerances
// allowed around them, and the constants chosen where the seed gives none. They live in a
// criteria file (study/seed/claims.toml, read by claims/criteria_file.hpp); the judging and the
// criterion texts both read them from here.
#include <string>
#include <vector>

namespace rbc::claims {

struct Criteria {
  double min_steady_strain = 0;  ///< steady strain units a run must average over
  double max_perimeter_drift = 0;  ///< the membrane's shape targets: a run past them is named
  double max_area_drift = 0;

  double claim2_capillary = 0;

  // Claim 4: the smallest max Qc/Q0 without adhesion and the gain adhesion brings.
  double smallest_max_flux = 0;
  double smallest_max_tolerance = 0;
  double gain_capillary = 0;
  double gain_adhesion = 0;  ///< the eps_bar nearest this at gain_capillary
  double gain_introduction = 0;
  double gain_results = 0;
  double best_adhesive_max_flux = 0;
  double gain_tolerance = 0;  ///< absolute, in the gain

  // Claim 5: adhesion lowers, then raises [eta].
  double wide_share = 0;     ///< at least this share of the (Ca, phi) points
  double viscosity_gap = 0;  ///< (eta(0) - eta_min) / eta(0)
  double gap_tolerance = 0;  ///< absolute, in the gap

  double dense_hematocrit = 0;  ///< claims 6, 9, 10

  double merge_tolerance = 0;  ///< claim 7's equivalence margin, relative

  // Claim 9: the concentration profile.
  double smoothing_half_width = 0;  ///< in units of W
  int profile_peaks = 0;
  double central_half_width = 0;  ///< "the centre": |y/W - 1/2| < this

  // Claims 8 and 10: reversible against the bonds-free break-up rate.
  double reversible_fraction = 0;
  double fraction_low = 0;
  double fraction_high = 0;
  double reversible_rate = 0;  ///< without a baseline
  double rate_low = 0;
  double rate_high = 0;
  double physiological_adhesion = 0;
  std::vector<double> seed_reversible;
  std::vector<double> seed_irreversible;
  double seed_reversibility_hematocrit = 0;
  double seed_reversibility_capillary = 0;
};

/// Reads a criteria file: every key required, none unknown, ranges checked
/// (std::invalid_argument, one line naming the file and the key).
Criteria parse_criteria(const std::string& text, const std::string& origin);
Criteria read_criteria(const std::string& path);

}  // namespace rbc::claims
