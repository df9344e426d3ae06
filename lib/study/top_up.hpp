#pragma once
// More placement seeds where a point's seeds disagree: where aggregates never break up, one
// run's Qc/Q0 is a draw far wider than at the centre, and a few seeds leave the mean uncertain
// (docs/accuracy.md, "seeds"). After the runs of a study, a
// point whose seeds have all finished is pooled (analysis::pool_estimate); if the pooled
// relative error of its Qc/Q0 is above the profile's target_error, the point is given the seeds
// that error needs, within the profile's max_seeds. The numbers go into runs/<profile>/seeds.json,
// which the next expansion reads (study::expand's `extra`): so `make top-up` followed by `make
// figures` runs only the new seeds' cases, and a point's seeds are never lowered (nothing that
// ran is dropped). The claims' asks (results/seed_ask.hpp) are granted alike, within max_seeds:
// seeds where a verdict turns on an effect that more of them would show.
#include <filesystem>
#include <string>
#include <vector>

#include "results/seed_ask.hpp"
#include "study/study.hpp"

namespace rbc::study {

/// Seeds for a pooled relative error of `target`, from n seeds whose pooled relative error is
/// `error`: the standard error of a mean falls as 1/sqrt(seeds), so ceil(n (error/target)^2),
/// kept within [n, max_seeds].
int seeds_needed(int n, double error, double target, int max_seeds);

struct TopUp {
  std::string point;
  int from = 0, to = 0;
  double relative_error = 0;  ///< the pooled relative error of Qc/Q0 with `from` seeds
  int claim = 0;              ///< the claim whose ask set `to`; 0 where the error did
  bool granted = true;        ///< false: a claim asked `to`, beyond max_seeds, and got nothing
};

/// The points of `study` that need more seeds, judged from the avg.json of their runs in
/// runs/<case>/ and from the claims' `asks`; points with an unfinished seed are left for later.
/// `extra` gains those granted.
std::vector<TopUp> top_up(const Study& study, const std::filesystem::path& runs, ExtraSeeds& extra,
                          const std::vector<results::SeedAsk>& asks = {});

/// runs/<profile>/seeds.json: {"seeds": {"<point>": n, ...}}. Throws std::invalid_argument
/// naming `origin` if it is malformed.
ExtraSeeds parse_extra_seeds(const std::string& text, const std::string& origin);
std::string extra_seeds_text(const ExtraSeeds& extra);

}  // namespace rbc::study
