#include "study/cost.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

namespace rbc::study {

CostTally tally(const std::vector<CaseCost>& cases) {
  CostTally t;
  std::set<std::string> seen;
  for (const CaseCost& c : cases) {
    if (!seen.insert(c.name).second) continue;
    ++t.runs;
    if (c.stopped) ++t.stopped;
    if (!c.finished) continue;
    ++t.finished;
    if (!c.cost) continue;
    ++t.recorded;
    t.cpu_seconds += c.cost->cpu_seconds;
    t.wall_seconds += c.cost->wall_seconds;
    t.lattice_updates += c.cost->lattice_updates;
    if (c.cost->wall_seconds > t.longest_wall_seconds) {
      t.longest_wall_seconds = c.cost->wall_seconds;
      t.longest_case = c.name;
    }
  }
  return t;
}

namespace {

std::string row(const std::string& what, const CostTally& t) {
  const std::string finished =
      t.recorded == t.finished ? fmt::format("{}", t.finished) : fmt::format("{} ({} recorded their cost)", t.finished, t.recorded);
  const std::string longest =
      t.longest_case.empty() ? "" : fmt::format("{:.3g} ({})", t.longest_wall_seconds / 60, t.longest_case);
  return fmt::format("| {} | {} | {} | {} | {:.3g} | {:.3g} | {} |\n", what, t.runs, finished, t.stopped,
                     t.cpu_seconds / 3600, t.wall_seconds / 3600, longest);
}

}  // namespace

std::string cost_table(const std::string& profile, const std::vector<StudyRuns>& studies) {
  std::set<std::string> names;
  std::vector<CaseCost> every;
  std::string rows;
  for (const StudyRuns& s : studies) {
    if (s.cases.empty()) throw std::invalid_argument("study " + s.study + " has no runs");
    if (!names.insert(s.study).second) throw std::invalid_argument("study " + s.study + " named twice");
    rows += row(s.study, tally(s.cases));
    every.insert(every.end(), s.cases.begin(), s.cases.end());
  }
  const CostTally all = tally(every);
  return fmt::format(
      "# Cost of profile {}\n\n"
      "| study | runs | finished | stopped on a guard | CPU hours | run time, hours | the longest run, min |\n"
      "|---|---|---|---|---|---|---|\n{}{}\n"
      "A run stopped on a guard says where and why in its raw.h5.failed. Run time is summed over the runs: divide by the runs made side by side (JOBS) for the time "
      "to wait. A run shared by several studies counts in each study's row and once in the last; "
      "{:.3g} million lattice updates per CPU second overall.\n",
      profile, rows, row("every run once", all), all.cpu_seconds > 0 ? all.lattice_updates / all.cpu_seconds / 1e6 : 0.0);
}

}  // namespace rbc::study
