#include "fit/tradeoff_table.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rbc::fit {

using nlohmann::json;

std::string tradeoff_markdown(const json& t) {
  const auto pct = [](const json& e) {
    return e.is_object() ? fmt::format("{:+.2f} ± {:.2f} %", 100 * e["mean"].get<double>(), 100 * e["stderr"].get<double>())
                         : std::string("n/a");
  };
  std::string md =
      "| case (Ca, λ, ε̄, φ) | knob | value | Qc/Q0 − finest | [η] − finest | concentration profile L2 | CPU s per strain unit "
      "| largest area / perimeter drift, Mach |\n"
      "|---|---|---|---|---|---|---|---|\n";
  // Stability: how far the worst cell's area and perimeter strayed, and the largest Mach number.
  const auto stability = [](const json& q) {
    if (!q.is_object() || !q.contains("area_drift")) return std::string("—");
    return fmt::format("{:.1e} / {:.1e}, {:.3f}", q["area_drift"].get<double>(), q["perimeter_drift"].get<double>(),
                       q["max_mach"].get<double>());
  };
  for (const json& g : t["groups"]) {
    const json& c = g["case"];
    const std::string label = fmt::format("{}, {}, {}, {:.2f}", c["capillary"].get<double>(), c["viscosity_contrast"].get<double>(),
                                          c["adhesion_energy"].get<double>(), c["hematocrit"].get<double>());
    for (const json& r : g["runs"]) {
      const std::string value = r["value"].is_string() ? r["value"].get<std::string>() : fmt::format("{:.3g}", r["value"].get<double>());
      const bool finest = r["value"] == g["finest"];
      const double l2 = r["concentration_difference"].is_number() ? r["concentration_difference"].get<double>() : NAN;
      md += fmt::format("| {} | {} | {}{} | {} | {} | {} | {:.3g} | {} |\n", label, g["knob"].get<std::string>(), value,
                        finest ? " (finest)" : "", finest ? "—" : pct(r["flux_ratio_change"]),
                        finest ? "—" : pct(r["viscosity_change"]),
                        finest || !std::isfinite(l2) ? "—" : fmt::format("{:.1f} %", 100 * l2),
                        r["cpu_seconds_per_strain"].get<double>(), stability(r["quality"]));
    }
  }
  if (t.contains("paired") && !t["paired"].empty()) {
    const auto summary = [](const json& e) {
      if (!e.is_object()) return std::string("n/a | n/a | n/a");
      const auto or_na = [](const json& v) { return v.is_number() ? fmt::format("{:.2f} %", 100 * v.get<double>()) : std::string("n/a"); };
      const std::string mean = e["stderr"].is_number()
                                   ? fmt::format("{:+.2f} ± {:.2f} %", 100 * e["mean"].get<double>(), 100 * e["stderr"].get<double>())
                                   : fmt::format("{:+.2f} %", 100 * e["mean"].get<double>());
      return fmt::format("{} | {} | {:.2f} %", mean, or_na(e["sd"]), 100 * e["pair_stderr"].get<double>());
    };
    const auto text = [](const json& v) { return v.is_string() ? v.get<std::string>() : fmt::format("{:.3g}", v.get<double>()); };
    md += "\nPaired changes over cases and seeds: each knob value against its finest, the mean change with its standard\n"
          "error (sd / √pairs), the pairs' sd, and one pair's error from its two runs' block averages\n\n"
          "| knob | value vs finest | pairs (cases) | Qc/Q0 change | sd | one pair's error | [η] change | sd | one pair's error |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const json& p : t["paired"])
      md += fmt::format("| {} | {} vs {} | {} ({}) | {} | {} |\n", p["knob"].get<std::string>(), text(p["value"]), text(p["finest"]),
                        p["pairs"].get<std::size_t>(), p["cases"].get<std::size_t>(), summary(p["flux_ratio_change"]),
                        summary(p["viscosity_change"]));
  }
  if (!t.contains("replicas") || t["replicas"].empty()) return md;
  const auto spread = [](const json& e) {
    return e.is_object() ? fmt::format("{:.4g} | {:.2f} % | {:.2f} %", e["mean"].get<double>(), 100 * e["relative_sd"].get<double>(),
                                       100 * e["relative_stderr"].get<double>())
                         : std::string("n/a | n/a | n/a");
  };
  md += "\nReplicas (placement seeds) at the centre, and at any knob value run with several: the spread of single runs\n\n"
        "| case (Ca, λ, ε̄, φ) | setting | seeds | Qc/Q0 | run-to-run sd | mean stderr | [η] | run-to-run sd | mean stderr |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& g : t["replicas"]) {
    const json& c = g["case"];
    const json knob = g.value("knob", json(nullptr)), value = g.value("value", json(nullptr));
    const std::string setting =
        knob.is_null() ? std::string("centre")
                       : knob.get<std::string>() + " " +
                             (value.is_string() ? value.get<std::string>() : fmt::format("{:.3g}", value.get<double>()));
    md += fmt::format("| {}, {}, {}, {:.2f} | {} | {} | {} | {} |\n", c["capillary"].get<double>(), c["viscosity_contrast"].get<double>(),
                      c["adhesion_energy"].get<double>(), c["hematocrit"].get<double>(), setting, g["seeds"].get<std::size_t>(),
                      spread(g["flux_ratio"]), spread(g["normalized_viscosity"]));
  }
  return md;
}

}  // namespace rbc::fit
