// Figure "tradeoff" (docs/accuracy.md): what each numerical shortcut costs in accuracy.
// For every physical case of rbc-fit tradeoff, each knob value's |change| of Qc/Q0 and of [eta]
// against its knob's finest run, with the combined standard error, against the CPU seconds per
// strain unit; the replicas' run-to-run spread (other placement seeds at the centre) as a
// horizontal line per case: changes below it are not resolved by single runs.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "plot/figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> tradeoff_figure(const Inputs& in, const std::string& dir) {
  if (in.tradeoffs.size() != 1 || !in.averages.empty() || !in.optima.empty() || !in.raws.empty())
    throw std::invalid_argument("figure tradeoff takes one tradeoff fit (rbc-fit tradeoff)");
  const results::Tradeoff& t = in.tradeoffs[0];
  if (t.groups.empty()) throw std::invalid_argument("figure tradeoff: the fit holds no knob series (groups is empty)");
  // Cases in order of first appearance; one index block per case.
  std::vector<results::TradeoffCase> cases;
  for (const results::KnobSeries& g : t.groups)
    if (std::find(cases.begin(), cases.end(), g.case_) == cases.end()) cases.push_back(g.case_);
  const std::string table = dir + "/tradeoff.dat", spread = dir + "/tradeoff-replicas.dat";
  std::ofstream out(table), rep(spread);
  std::string labels;
  double cheapest = INFINITY, dearest = 0;  // the plotted costs, for the x range
  for (const results::TradeoffCase& c : cases) {
    out << fmt::format("# Ca {} lambda {} eps_bar {}\n# cpu_s_per_strain |dQ|% stderr% |d[eta]|% stderr% label\n",
                       c.capillary, c.viscosity_contrast, c.adhesion_energy);
    for (const results::KnobSeries& g : t.groups) {
      if (!(g.case_ == c)) continue;
      for (const results::TradeoffRun& r : g.runs) {
        if (r.value == g.finest || !r.flux_ratio_change || !r.viscosity_change) continue;
        // Short labels: R0=10, Re=0.5, L/W=8, bgk, tau=0.8 (tau_out).
        const std::string knob = g.knob == "radius_lattice" ? "R0=" : g.knob == "reynolds" ? "Re="
                                 : g.knob == "length"       ? "L/W="
                                 : g.knob == "tau_out"      ? "tau="
                                                            : "";
        cheapest = std::min(cheapest, r.cpu_seconds_per_strain);
        dearest = std::max(dearest, r.cpu_seconds_per_strain);
        out << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {}{}\n", r.cpu_seconds_per_strain,
                           100 * std::abs(r.flux_ratio_change->mean), 100 * r.flux_ratio_change->stderr_,
                           100 * std::abs(r.viscosity_change->mean), 100 * r.viscosity_change->stderr_, knob,
                           results::knob_text(r.value));
      }
    }
    out << "\n\n";
    // The replica spread of this case (NaN: none measured), as one line across the plot.
    double flux_sd = NAN, viscosity_sd = NAN;
    for (const results::ReplicaGroup& r : t.replicas)
      if (r.case_ == c && !r.knob) {  // the centre's
        if (r.flux_ratio) flux_sd = 100 * r.flux_ratio->relative_sd;
        if (r.normalized_viscosity) viscosity_sd = 100 * r.normalized_viscosity->relative_sd;
      }
    rep << fmt::format("{} {}\n\n\n", flux_sd, viscosity_sd);
    // One word per case (gnuplot's word() splits at blanks).
    labels += fmt::format("{}Ca={:g},λ={:g},ε̄={:g}", labels.empty() ? "" : " ", c.capillary, c.viscosity_contrast,
                          c.adhesion_energy);
  }
  if (!out || !rep) throw std::runtime_error(table + ": cannot write");
  if (!(dearest > 0)) cheapest = dearest = 1;
  // The centre every knob is moved from, as the study set it (the first case's; the cases
  // share the numerics).
  std::string centre;
  const auto& c0 = t.groups.front().centre;
  for (const auto& [key, name] : std::vector<std::pair<std::string, std::string>>{
           {"radius_lattice", "R0"}, {"reynolds", "Re"}, {"length", "L/W"}, {"tau_out", "τ_{out}"}, {"collision", ""}, {"kernel", ""}})
    if (const auto it = c0.find(key); it != c0.end())
      centre += fmt::format("{}{}{}", centre.empty() ? "" : ", ", name.empty() ? "" : name + " = ", results::knob_text(it->second));
  return {{"table", "'" + table + "'"},
          {"xmin", fmt::format("{:.6g}", cheapest / 1.6)},
          {"xmax", fmt::format("{:.6g}", dearest * 1.6)},
          {"centre", "'" + centre + "'"},
          {"replicas", "'" + spread + "'"},
          {"cases", std::to_string(cases.size())},
          {"case_labels", "'" + labels + "'"}};
}

}  // namespace rbc::plot
