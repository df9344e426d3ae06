#include "results/seed_ask.hpp"

#include <cmath>

namespace rbc::results {

bool asks_of(const SeedAsk& ask, const Average& run) {
  Case c = run.case_;
  c.seed = 0;
  // Both come from avg.json files (the ask's through a pooled point): equal as written.
  return c == ask.point && std::abs(run.hematocrit - ask.hematocrit) <= 1e-9 * std::abs(ask.hematocrit);
}

}  // namespace rbc::results
