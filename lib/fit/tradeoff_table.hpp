#pragma once
// The speed-accuracy trade as Markdown (figures/PROFILE/tradeoff.md, docs/accuracy.md): one row
// per knob value of each case against the knob's finest (lib/fit/tradeoff.hpp), then the
// replicas' spread and the paired summary.
#include <nlohmann/json.hpp>
#include <string>

namespace rbc::fit {

std::string tradeoff_markdown(const nlohmann::json& tradeoff);

}  // namespace rbc::fit
