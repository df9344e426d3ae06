// Figure "tradeoff" (issue 7, docs/accuracy.md): what each numerical shortcut costs in accuracy.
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

using nlohmann::json;

std::map<std::string, std::string> tradeoff_figure(const Inputs& in, const std::string& dir) {
  if (in.fits.size() != 1 || !in.averages.empty() || !in.raws.empty() || in.fits[0]["fit"] != "tradeoff")
    throw std::invalid_argument("figure tradeoff takes one tradeoff fit (rbc-fit tradeoff)");
  const json& t = in.fits[0];
  // Cases in order of first appearance; one index block per case.
  std::vector<json> cases;
  for (const json& g : t["groups"])
    if (std::find(cases.begin(), cases.end(), g["case"]) == cases.end()) cases.push_back(g["case"]);
  const std::string table = dir + "/tradeoff.dat", spread = dir + "/tradeoff-replicas.dat";
  std::ofstream out(table), rep(spread);
  std::string labels;
  for (const json& c : cases) {
    out << fmt::format("# Ca {} lambda {} eps_bar {}\n# cpu_s_per_strain |dQ|% stderr% |d[eta]|% stderr% label\n",
                       c["capillary"].get<double>(), c["viscosity_contrast"].get<double>(), c["adhesion_energy"].get<double>());
    for (const json& g : t["groups"]) {
      if (g["case"] != c) continue;
      for (const json& r : g["runs"]) {
        if (r["value"] == g["finest"] || !r["flux_ratio_change"].is_object() || !r["viscosity_change"].is_object()) continue;
        // Short labels: R0=10, Re=0.5, L/W=8, bgk, tau=0.8 (tau_out).
        const std::string knob = g["knob"] == "radius_lattice" ? "R0=" : g["knob"] == "reynolds" ? "Re="
                                 : g["knob"] == "length"       ? "L/W="
                                 : g["knob"] == "tau_out"      ? "tau="
                                                               : "";
        const std::string value = r["value"].is_string() ? r["value"].get<std::string>() : fmt::format("{:.3g}", r["value"].get<double>());
        out << fmt::format("{:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {}{}\n", r["cpu_seconds_per_strain"].get<double>(),
                           100 * std::abs(r["flux_ratio_change"]["mean"].get<double>()),
                           100 * r["flux_ratio_change"]["stderr"].get<double>(),
                           100 * std::abs(r["viscosity_change"]["mean"].get<double>()),
                           100 * r["viscosity_change"]["stderr"].get<double>(), knob, value);
      }
    }
    out << "\n\n";
    // The replica spread of this case (NaN: none measured), as one line across the plot.
    double flux_sd = NAN, viscosity_sd = NAN;
    if (t.contains("replicas"))
      for (const json& r : t["replicas"])
        if (r["case"] == c && r.value("knob", json(nullptr)).is_null()) {  // the centre's
          if (r["flux_ratio"].is_object()) flux_sd = 100 * r["flux_ratio"]["relative_sd"].get<double>();
          if (r["normalized_viscosity"].is_object()) viscosity_sd = 100 * r["normalized_viscosity"]["relative_sd"].get<double>();
        }
    rep << fmt::format("{} {}\n\n\n", flux_sd, viscosity_sd);
    // One word per case (gnuplot's word() splits at blanks).
    labels += fmt::format("{}Ca={:g},lambda={:g},eps={:g}", labels.empty() ? "" : " ", c["capillary"].get<double>(),
                          c["viscosity_contrast"].get<double>(), c["adhesion_energy"].get<double>());
  }
  if (!out || !rep) throw std::runtime_error(table + ": cannot write");
  return {{"table", "'" + table + "'"},
          {"replicas", "'" + spread + "'"},
          {"cases", std::to_string(cases.size())},
          {"case_labels", "'" + labels + "'"}};
}

}  // namespace rbc::plot
