#include "fit/tradeoff_table.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rbc::fit {

using results::knob_text;

namespace {

std::string pct(const std::optional<results::Estimate>& e) {
  return e ? fmt::format("{:+.2f} ± {:.2f} %", 100 * e->mean, 100 * e->stderr_) : std::string("n/a");
}

// Stability: how far the worst cell's area and perimeter strayed, and the largest Mach number.
std::string stability(const results::Quality& q) {
  return fmt::format("{:.1e} / {:.1e}, {:.3f}", q.area_drift, q.perimeter_drift, q.max_mach);
}

std::string case_label(const results::TradeoffCase& c) {
  return fmt::format("{}, {}, {}, {:.2f}", c.capillary, c.viscosity_contrast, c.adhesion_energy, c.hematocrit);
}

std::string summary(const std::optional<results::PairedSummary>& e) {
  if (!e) return "n/a | n/a | n/a";
  const std::string mean = e->stderr_ ? fmt::format("{:+.2f} ± {:.2f} %", 100 * e->mean, 100 * *e->stderr_)
                                      : fmt::format("{:+.2f} %", 100 * e->mean);
  const std::string sd = e->sd ? fmt::format("{:.2f} %", 100 * *e->sd) : std::string("n/a");
  return fmt::format("{} | {} | {:.2f} %", mean, sd, 100 * e->pair_stderr);
}

std::string spread(const std::optional<results::ReplicaSpread>& e) {
  return e ? fmt::format("{:.4g} | {:.2f} % | {:.2f} %", e->mean, 100 * e->relative_sd, 100 * e->relative_stderr)
           : std::string("n/a | n/a | n/a");
}

}  // namespace

std::string tradeoff_markdown(const results::Tradeoff& t) {
  std::string md =
      "| case (Ca, λ, ε̄, φ) | knob | value | Qc/Q0 − finest | [η] − finest | concentration profile L2 | CPU s per strain unit "
      "| largest area / perimeter drift, Mach |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const results::KnobSeries& g : t.groups)
    for (const results::TradeoffRun& r : g.runs) {
      const bool finest = r.value == g.finest;
      md += fmt::format("| {} | {} | {}{} | {} | {} | {} | {:.3g} | {} |\n", case_label(g.case_), g.knob, knob_text(r.value),
                        finest ? " (finest)" : "", finest ? "—" : pct(r.flux_ratio_change),
                        finest ? "—" : pct(r.viscosity_change),
                        finest || !r.concentration_difference ? "—" : fmt::format("{:.1f} %", 100 * *r.concentration_difference),
                        r.cpu_seconds_per_strain, stability(r.quality));
    }
  if (!t.paired.empty()) {
    md += "\nPaired changes over cases and seeds: each knob value against its finest, the mean change with its standard\n"
          "error (sd / √pairs), the pairs' sd, and one pair's error from its two runs' block averages\n\n"
          "| knob | value vs finest | pairs (cases) | Qc/Q0 change | sd | one pair's error | [η] change | sd | one pair's error |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const results::PairedChange& p : t.paired)
      md += fmt::format("| {} | {} vs {} | {} ({}) | {} | {} |\n", p.knob, knob_text(p.value), knob_text(p.finest), p.pairs,
                        p.cases, summary(p.flux_ratio_change), summary(p.viscosity_change));
  }
  if (t.replicas.empty()) return md;
  md += "\nReplicas (placement seeds) at the centre, and at any knob value run with several: the spread of single runs\n\n"
        "| case (Ca, λ, ε̄, φ) | setting | seeds | Qc/Q0 | run-to-run sd | mean stderr | [η] | run-to-run sd | mean stderr |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const results::ReplicaGroup& g : t.replicas) {
    const std::string setting = g.knob ? *g.knob + " " + (g.value ? knob_text(*g.value) : std::string()) : std::string("centre");
    md += fmt::format("| {} | {} | {} | {} | {} |\n", case_label(g.case_), setting, g.seeds, spread(g.flux_ratio),
                      spread(g.normalized_viscosity));
  }
  return md;
}

}  // namespace rbc::fit
