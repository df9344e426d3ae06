#pragma once
// The profile choice as Markdown (figures/PROFILE/profile-choice.md, docs/accuracy.md): one row
// per candidate (its verdict, largest changes, cost), then each candidate at each point.
#include <string>

#include "fit/profile_choice.hpp"

namespace rbc::fit {

std::string profile_choice_markdown(const ProfileChoice& choice);

/// "meets", "fails", "not resolved".
const char* verdict_text(Verdict v);

}  // namespace rbc::fit
