#pragma once
// A claim's ask for more placement seeds at one point. Where an effect a verdict turns on is
// not yet significant, the judge projects the seeds at which it would be if it stayed as
// measured (claims/significance.hpp, seeds_needed) and asks them of the points it rests on;
// rbc-validate writes the asks (results/seed_ask_file.hpp) and `make top-up` grants those
// within a study's max_seeds (study/top_up.hpp).
#include "results/average.hpp"

namespace rbc::results {

struct SeedAsk {
  Case point;             ///< the point's case, seed 0 (as pooled)
  double hematocrit = 0;  ///< achieved, as its averages have it
  int seeds = 0;          ///< in all, its finished seeds included
  int claim = 0;          ///< the claim that asks
};

/// Whether a run's average is of the point an ask names (its case without the seed, and its
/// achieved hematocrit).
bool asks_of(const SeedAsk& ask, const Average& run);

}  // namespace rbc::results
