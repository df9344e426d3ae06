#pragma once
// The speed-accuracy trade as Markdown (figures/PROFILE/tradeoff.md, docs/accuracy.md): one row
// per knob value of each case against the knob's finest (lib/fit/tradeoff.hpp), then the
// replicas' spread and the paired summary.
#include <string>

#include "results/tradeoff.hpp"

namespace rbc::fit {

std::string tradeoff_markdown(const results::Tradeoff& tradeoff);

}  // namespace rbc::fit
