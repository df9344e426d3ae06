#include "fit/profile_choice_table.hpp"

#include <fmt/format.h>

namespace rbc::fit {
namespace {

std::string numerics_text(const Numerics& n) {
  std::string s = fmt::format("R0 {:g}, Re {:g}, τ_out {:g}", n.radius_lattice, n.reynolds, n.tau_out);
  s += fmt::format(", k_l {:g}, k_s {:g}", n.stretching, n.area);
  if (n.collision != "trt") s += ", " + n.collision;
  if (n.kernel != "peskin4") s += ", " + n.kernel;
  return s;
}

std::string change_text(const analysis::Estimate& e, Within w) {
  const char* mark = w == Within::within ? "" : w == Within::outside ? " ✗" : " ?";
  return fmt::format("{:+.2f} ± {:.2f} %{}", 100 * e.mean, 100 * e.stderr_, mark);
}

std::string ratio_text(double r) { return r > 0 ? fmt::format("{:.3g}", r) : "—"; }

}  // namespace

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::meets: return "meets";
    case Verdict::fails: return "fails";
    case Verdict::not_resolved: return "not resolved";
  }
  return "";
}

std::string profile_choice_markdown(const ProfileChoice& c) {
  std::string md = fmt::format(
      "Reference: {} ({} points). Tolerances: |ΔQc/Q0| ≤ {:g} %, |Δ[η]| ≤ {:g} % at {:g} standard errors "
      "(✗ outside, ? not resolved).\n\n",
      numerics_text(c.reference), c.points.size(), 100 * c.tolerances.flux_ratio, 100 * c.tolerances.viscosity,
      c.tolerances.z);
  for (const std::string& f : c.reference_failures) md += "Reference run failed: " + f + "\n\n";
  md += "| candidate | verdict | largest \\|ΔQc/Q0\\| (points) | largest \\|Δ[η]\\| | CPU s per strain unit | × reference | × " +
        (c.baseline ? numerics_text(*c.baseline) : std::string("baseline")) + " | why |\n|---|---|---|---|---|---|---|---|\n";
  const auto largest = [&c](const CandidateResult& r, double change) {
    return r.compared > 0 ? fmt::format("{:.1f} % ({} of {})", 100 * change, r.compared, c.points.size()) : std::string("—");
  };
  for (const CandidateResult& r : c.candidates)
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", numerics_text(r.numerics), verdict_text(r.verdict),
                      largest(r, r.largest_flux_change), largest(r, r.largest_viscosity_change),
                      r.cpu_per_strain > 0 ? fmt::format("{:.3g}", r.cpu_per_strain) : "—",
                      ratio_text(r.cost_vs_reference), ratio_text(r.cost_vs_baseline), r.why);
  md += "\n| candidate | point (Ca, λ, ε̄, φ) | ΔQc/Q0 | Δ[η] | CPU s per strain unit | area / perimeter drift, Mach |\n"
        "|---|---|---|---|---|---|\n";
  for (const CandidateResult& r : c.candidates)
    for (const PointComparison& p : r.points) {
      const std::string point = fmt::format("{:g}, {:g}, {:g}, {:g}", p.point.capillary, p.point.viscosity_contrast,
                                            p.point.adhesion_energy, p.point.hematocrit);
      if (p.missing) continue;
      if (p.failure) {
        md += fmt::format("| {} | {} | stopped: {} | | | |\n", numerics_text(r.numerics), point, *p.failure);
        continue;
      }
      const bool compared = p.has_reference;
      md += fmt::format("| {} | {} | {} | {} | {:.3g} | {:.1e} / {:.1e}, {:.3f} |\n", numerics_text(r.numerics), point,
                        compared ? change_text(p.flux_change, p.flux) : "no reference",
                        compared ? change_text(p.viscosity_change, p.viscosity) : "no reference", p.cpu_per_strain,
                        p.area_drift, p.perimeter_drift, p.max_mach);
    }
  return md;
}

}  // namespace rbc::fit
