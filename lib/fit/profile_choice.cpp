#include "fit/profile_choice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rbc::fit {
namespace {

// Finer first: larger R0, smaller Re, smaller tau_out, stiffer membrane.
bool finer(const Numerics& a, const Numerics& b) {
  if (a.radius_lattice != b.radius_lattice) return a.radius_lattice > b.radius_lattice;
  if (a.reynolds != b.reynolds) return a.reynolds < b.reynolds;
  if (a.tau_out != b.tau_out) return a.tau_out < b.tau_out;
  if (a.stretching != b.stretching) return a.stretching > b.stretching;
  if (a.area != b.area) return a.area > b.area;
  return a < b;  // any remaining difference decides, so the reference is unique
}

// (x - r) / r with the two block errors combined to first order.
analysis::Estimate relative_change(const analysis::Estimate& x, const analysis::Estimate& r) {
  const double ratio = x.mean / r.mean;
  return {ratio - 1.0, std::abs(ratio) * std::hypot(x.stderr_ / x.mean, r.stderr_ / r.mean)};
}

std::string point_text(const PhysicalPoint& p) {
  return fmt::format("Ca {:g}, lambda {:g}, eps_bar {:g}, phi {:g}", p.capillary, p.viscosity_contrast,
                     p.adhesion_energy, p.hematocrit);
}

double cpu_per_strain(const ChoiceRun& r) { return r.strain > 0 ? r.cpu_seconds / r.strain : 0.0; }

using RunsAt = std::map<PhysicalPoint, const ChoiceRun*>;

// Mean over the points both finished of the ratio of their CPU seconds per strain unit.
double cost_ratio(const RunsAt& mine, const RunsAt& theirs) {
  double sum = 0;
  int n = 0;
  for (const auto& [point, run] : mine) {
    const auto it = theirs.find(point);
    if (run->failure || it == theirs.end() || it->second->failure) continue;
    const double other = cpu_per_strain(*it->second);
    if (other <= 0) continue;
    sum += cpu_per_strain(*run) / other;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace

Within classify(const analysis::Estimate& change, double tolerance, double z) {
  const double size = std::abs(change.mean), margin = z * change.stderr_;
  if (size + margin <= tolerance) return Within::within;
  if (size - margin > tolerance) return Within::outside;
  return Within::not_resolved;
}

Numerics finest_numerics(const std::vector<ChoiceRun>& runs) {
  const ChoiceRun* best = nullptr;
  for (const ChoiceRun& r : runs)
    if (!r.failure && (!best || finer(r.numerics, best->numerics))) best = &r;
  if (!best) throw std::invalid_argument("profile choice: no finished run to take as the reference");
  return best->numerics;
}

ProfileChoice compare_candidates(const std::vector<ChoiceRun>& runs, const Tolerances& tolerances,
                                 const std::optional<Numerics>& baseline) {
  ProfileChoice out;
  out.tolerances = tolerances;
  out.reference = finest_numerics(runs);
  std::map<Numerics, RunsAt> by_numerics;
  for (const ChoiceRun& r : runs) {
    const auto [it, added] = by_numerics[r.numerics].emplace(r.point, &r);
    if (!added)
      throw std::invalid_argument(fmt::format("profile choice: {} and {} are the same numerics at the same point",
                                              it->second->name, r.name));
  }
  const RunsAt& reference = by_numerics.at(out.reference);
  for (const auto& [point, run] : reference) {
    if (run->failure) out.reference_failures.push_back(run->name + ": " + *run->failure);
    else out.points.push_back(point);
  }
  if (baseline && by_numerics.contains(*baseline)) out.baseline = baseline;

  for (const auto& [numerics, at] : by_numerics) {
    if (numerics == out.reference) continue;
    CandidateResult c;
    c.numerics = numerics;
    c.cost_vs_reference = cost_ratio(at, reference);
    if (out.baseline) c.cost_vs_baseline = cost_ratio(at, by_numerics.at(*out.baseline));
    std::string failure, outside;
    bool unresolved = false;
    int missing = 0;
    double cpu = 0;
    int finished = 0;
    const auto compare = [&](const PhysicalPoint& point, const ChoiceRun* run, const ChoiceRun* ref) {
      PointComparison p;
      p.point = point;
      p.has_reference = ref != nullptr;
      if (!run) {
        p.missing = true;
        ++missing;
      } else if (run->failure) {
        p.failure = run->failure;
        if (failure.empty()) failure = fmt::format("stopped at {}: {}", point_text(point), *run->failure);
      } else {
        p.cpu_per_strain = cpu_per_strain(*run);
        p.area_drift = run->area_drift;
        p.perimeter_drift = run->perimeter_drift;
        p.max_mach = run->max_mach;
        cpu += p.cpu_per_strain;
        ++finished;
        if (ref) {
          p.flux_change = relative_change(run->flux_ratio, ref->flux_ratio);
          p.viscosity_change = relative_change(run->viscosity, ref->viscosity);
          p.flux = classify(p.flux_change, tolerances.flux_ratio, tolerances.z);
          p.viscosity = classify(p.viscosity_change, tolerances.viscosity, tolerances.z);
          ++c.compared;
          c.largest_flux_change = std::max(c.largest_flux_change, std::abs(p.flux_change.mean));
          c.largest_viscosity_change = std::max(c.largest_viscosity_change, std::abs(p.viscosity_change.mean));
          if (outside.empty() && (p.flux == Within::outside || p.viscosity == Within::outside))
            outside = fmt::format("outside the tolerance at {}: Qc/Q0 {:+.1f} %, [eta] {:+.1f} %", point_text(point),
                                  100 * p.flux_change.mean, 100 * p.viscosity_change.mean);
          if (p.flux == Within::not_resolved || p.viscosity == Within::not_resolved) unresolved = true;
        }
      }
      c.points.push_back(std::move(p));
    };
    for (const PhysicalPoint& point : out.points) {
      const auto it = at.find(point);
      compare(point, it == at.end() ? nullptr : it->second, reference.at(point));
    }
    // Points without a reference run: stability only (a stiff case run to see whether it holds).
    for (const auto& [point, run] : at)
      if (std::find(out.points.begin(), out.points.end(), point) == out.points.end()) compare(point, run, nullptr);
    c.cpu_per_strain = finished > 0 ? cpu / finished : 0.0;
    if (!failure.empty()) {
      c.verdict = Verdict::fails;
      c.why = failure;
    } else if (!outside.empty()) {
      c.verdict = Verdict::fails;
      c.why = outside;
    } else if (missing > 0) {
      c.verdict = Verdict::not_resolved;
      c.why = fmt::format("not run at {} of the {} reference points", missing, out.points.size());
    } else if (unresolved) {
      c.verdict = Verdict::not_resolved;
      c.why = fmt::format("a change lies within {:g} errors of its tolerance", tolerances.z);
    } else {
      c.verdict = Verdict::meets;
      c.why = fmt::format("within {:g} % (Qc/Q0) and {:g} % ([eta]) at every point", 100 * tolerances.flux_ratio,
                          100 * tolerances.viscosity);
    }
    out.candidates.push_back(std::move(c));
  }
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const CandidateResult& a, const CandidateResult& b) { return a.cpu_per_strain < b.cpu_per_strain; });
  return out;
}

}  // namespace rbc::fit
