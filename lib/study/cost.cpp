#include "study/cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace rbc::study {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

RunKeys run_keys(units::Scene scene) {
  RunKeys keys;
  keys.panel = {scene.flow.kind, scene.flow.capillary, scene.cells.viscosity_contrast};
  scene.cells.seed = 1;
  keys.point = units::to_toml(scene);
  scene.cells.hematocrit = 0;
  scene.cells.count.reset();
  scene.cells.viscosity_contrast = 1;
  scene.flow.capillary = 1;
  scene.adhesion.energy = 0;
  keys.numerics = units::to_toml(scene);
  keys.reynolds = scene.flow.reynolds;
  scene.flow.reynolds = 1;
  scene.numerics.stretching = units::Scene{}.numerics.stretching;
  scene.numerics.area = units::Scene{}.numerics.area;
  keys.numerics_at_re1 = units::to_toml(scene);
  return keys;
}

CostTally tally(const std::vector<CaseCost>& cases, const std::vector<CaseCost>& known) {
  std::map<std::string, std::vector<double>> of_point, of_numerics, at_re1;
  for (const CaseCost& c : known) {
    if (!c.finished || !c.cost) continue;
    if (!c.point.empty()) of_point[c.point].push_back(c.cost->cpu_seconds);
    if (!c.numerics.empty()) of_numerics[c.numerics].push_back(c.cost->cpu_seconds);
    if (!c.numerics_at_re1.empty() && c.reynolds > 0) at_re1[c.numerics_at_re1].push_back(c.cost->cpu_seconds * c.reynolds);
  }
  CostTally t;
  std::set<std::string> seen;
  std::vector<double> finished_cpu;
  std::vector<const CaseCost*> unfinished;
  for (const CaseCost& c : cases) {
    if (!seen.insert(c.name).second) continue;
    ++t.runs;
    if (c.stopped && !c.finished) {
      ++t.stopped;
      continue;
    }
    if (!c.finished) {
      unfinished.push_back(&c);
      continue;
    }
    ++t.finished;
    if (!c.cost) continue;
    ++t.recorded;
    finished_cpu.push_back(c.cost->cpu_seconds);
    t.cpu_seconds += c.cost->cpu_seconds;
    t.wall_seconds += c.cost->wall_seconds;
    t.lattice_updates += c.cost->lattice_updates;
    if (c.cost->wall_seconds > t.longest_wall_seconds) {
      t.longest_wall_seconds = c.cost->wall_seconds;
      t.longest_case = c.name;
    }
  }
  for (const CaseCost* c : unfinished) {
    const auto seeds = of_point.find(c->point);
    const auto alike = of_numerics.find(c->numerics);
    const auto scaled = at_re1.find(c->numerics_at_re1);
    if (seeds != of_point.end()) {
      double sum = 0;
      for (const double v : seeds->second) sum += v;
      t.cpu_seconds_to_go += sum / static_cast<double>(seeds->second.size());
    } else if (alike != of_numerics.end()) {
      t.cpu_seconds_to_go += median(alike->second);
    } else if (scaled != at_re1.end() && c->reynolds > 0) {
      t.cpu_seconds_to_go += median(scaled->second) / c->reynolds;
    } else if (!finished_cpu.empty()) {
      t.cpu_seconds_to_go += median(finished_cpu);
      ++t.estimated_from_the_median;
    } else {
      ++t.unestimated;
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
  std::string to_go = t.finished + t.stopped == t.runs ? "0" : fmt::format("{:.3g}", t.cpu_seconds_to_go / 3600);
  if (t.estimated_from_the_median > 0) to_go += fmt::format(" ({} from the median)", t.estimated_from_the_median);
  if (t.unestimated > 0) to_go += fmt::format(" (+ {} unknown)", t.unestimated);
  return fmt::format("| {} | {} | {} | {} | {:.3g} | {:.3g} | {} | {} |\n", what, t.runs, finished, t.stopped,
                     t.cpu_seconds / 3600, t.wall_seconds / 3600, longest, to_go);
}

}  // namespace

std::string cost_table(const std::string& profile, const std::vector<StudyRuns>& studies) {
  std::set<std::string> names;
  std::vector<CaseCost> every;
  std::string rows;
  for (const StudyRuns& s : studies) {
    if (s.cases.empty()) throw std::invalid_argument("study " + s.study + " has no runs");
    if (!names.insert(s.study).second) throw std::invalid_argument("study " + s.study + " named twice");
    every.insert(every.end(), s.cases.begin(), s.cases.end());
  }
  for (const StudyRuns& s : studies) rows += row(s.study, tally(s.cases, every));
  const CostTally all = tally(every, every);
  // By panel: each run once (the first listing of a name carries its panel).
  std::map<std::optional<Panel>, std::vector<CaseCost>> by_panel;
  std::set<std::string> placed;
  for (const CaseCost& c : every)
    if (placed.insert(c.name).second) by_panel[c.panel].push_back(c);
  std::string panels;
  for (const auto& [panel, cases] : by_panel) {
    const std::string what =
        !panel ? std::string("scene unknown")
               : fmt::format("Ca = {:g}, λ = {:g}{}", panel->capillary, panel->viscosity_contrast,
                             panel->flow == "channel" ? "" : " (" + panel->flow + ")");
    panels += row(what, tally(cases, every));
  }
  return fmt::format(
      "# Cost of profile {}\n\n"
      "| study | runs | finished | stopped on a guard | CPU hours | run time, hours | the longest run, min | to run, CPU hours |\n"
      "|---|---|---|---|---|---|---|---|\n{}{}\n"
      "A run stopped on a guard says where and why in its raw.h5.failed, and is not in what is to run: rerun as it is, it would stop again. An unfinished run is estimated "
      "at the mean CPU time of its point's finished seeds, else at the median of the finished runs with its numerics "
      "(resolution, Reynolds number, run length), else at that of those at any Re scaled as 1/Re, else at the median of its study's finished runs. Run time is summed over the runs: divide by the runs made side by side (JOBS) for the time "
      "to wait. A run shared by several studies counts in each study's row and once in the last; "
      "{:.3g} million lattice updates per CPU second overall.\n\n"
      "## Every run once, by panel\n\n"
      "| panel | runs | finished | stopped on a guard | CPU hours | run time, hours | the longest run, min | to run, CPU hours |\n"
      "|---|---|---|---|---|---|---|---|\n{}",
      profile, rows, row("every run once", all), all.cpu_seconds > 0 ? all.lattice_updates / all.cpu_seconds / 1e6 : 0.0,
      panels);
}

}  // namespace rbc::study
