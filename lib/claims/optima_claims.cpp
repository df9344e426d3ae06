// Claims 1-4: the optimal hematocrit and the optimal adhesion, from the fits of flux-hematocrit.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "claims/checks.hpp"
#include "claims/criteria.hpp"
#include "claims/curve.hpp"
#include "claims/select.hpp"
#include "results/optimum_fit_file.hpp"

namespace rbc::claims {
namespace {


const std::vector<results::FitGroup>* groups(const results::OptimumFit& fit) { return &fit.groups; }

int seeds_of(double dof) { return std::isfinite(dof) ? static_cast<int>(dof) + 1 : 1; }

std::string seeds_phrase(int needed) {
  return needed > 0 ? fmt::format("{} seeds a point", needed) : "more than 64 seeds a point, or a longer run";
}

}  // namespace

Verdict optimal_hematocrit_exists(const Judged& j) {
  const std::string s = "Qc/Q0(phi) has an interior maximum (an optimal hematocrit) for every Ca and eps_bar studied";
  const std::vector<results::FitGroup>* g = groups(j.pooled.flux_fit);
  if (!g || g->empty()) return missing(1, s, "no optimal-hematocrit fit");
  const analysis::BiasRange& bias = j.runs.bias.flux_ratio;
  int shown = 0, beyond = 0, monotonic = 0, total = 0, needed = 0;
  std::string weakest;
  double weakest_excess = INFINITY;
  struct Unshown {
    const results::FitGroup* group;
    double best_x;
    int seeds;  // that its best inner point would need
  };
  std::vector<Unshown> unshown;
  for (const results::FitGroup& x : *g) {
    ++total;
    const Extremum e = extremum_of(curve_of(x), +1);
    shown += e.shown;
    beyond += e.shown && !within_bias(e.excess, bias);
    monotonic += e.monotonic && !within_bias(e.end_excess, bias);
    if (!e.shown && e.best_candidate.ok()) {
      const int n = seeds_needed(e.best_candidate.mean, e.best_candidate.err, seeds_of(fit_dof(x)));
      needed = n < 0 || needed < 0 ? -1 : std::max(needed, n);
      unshown.push_back({&x, e.best_x, n});
    }
    const double excess = e.shown ? e.excess : -INFINITY;
    if (excess < weakest_excess) {
      weakest_excess = excess;
      weakest = fmt::format("Ca {}, eps_bar {}: {}", capillary(x), adhesion(x),
                            e.shown ? fmt::format("peak {:.0f} % above the nearer end", 100 * e.excess)
                                    : fmt::format("best inner point (phi {:.3g}) {} above the nearer end", e.best_x, show(e.best_candidate)));
    }
  }
  Verdict v{1, s,
            fmt::format("{} of {} (Ca, eps_bar) groups show a maximum inside the phi range ({} by more than the bias), {} significantly monotonic; weakest: {}",
                        shown, total, beyond, monotonic, weakest),
            fmt::format("reproduced if every group's data show a maximum (an inner point above both end points at {:.0f} %) exceeding the nearer end by more than the bias of Qc/Q0; "
                        "not reproduced if some group's end point lies significantly above every other point by more than the bias",
                        100 * confidence),
            Outcome::not_resolved, {}, {}, {}};
  // A group whose runs do not cover the fit's phi values is not judged (fit/optima.hpp); while
  // one is missing, "every group" cannot be shown.
  const auto cut = left_out(j.runs.flux_fit, [](const results::GroupCase&) { return true; });
  v.measured += left_out_text(cut, "phi");
  if (beyond == total && cut.empty()) v.outcome = Outcome::reproduced;
  else if (monotonic > 0) v.outcome = Outcome::not_reproduced;
  else if (!cut.empty()) v.would_change = fmt::format("the runs that complete the {} groups left out", cut.size());
  else if (shown == total) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("Qc/Q0", bias);
  } else
    v.would_change = fmt::format("{} groups show no maximum; their best inner points would need {}", total - shown, seeds_phrase(needed));
  // Its best inner point above both ends: those three points.
  for (const Unshown& u : unshown)
    for (const double x : {u.group->data.front().x, u.best_x, u.group->data.back().x}) ask(v, *u.group, x, u.seeds);
  return v;
}

Verdict optimal_hematocrit_moves(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("At Ca = {} the optimal hematocrit moves to higher phi as eps_bar grows", c.claim2_capillary);
  const auto m = by_ca_eps(j.pooled.flux_fit);
  const auto it = m.find(c.claim2_capillary);
  if (it == m.end() || !it->second.count(0.0) || it->second.size() < 2)
    return missing(2, s, fmt::format("Ca = {} groups at eps_bar = 0 and above", c.claim2_capillary));
  const results::FitGroup &g0 = *it->second.at(0.0), &g1 = *it->second.rbegin()->second;
  const double eps1 = it->second.rbegin()->first;
  const Curve c0 = curve_of(g0), c1 = curve_of(g1);
  const Extremum e0 = extremum_of(c0, +1), e1 = extremum_of(c1, +1);
  // phi* where the data peak, not the fit's vertex: a peak sharper than the cubic puts that vertex
  // off the data, and where the points' errors differ tenfold (precise dilute points, scattered
  // locked aggregates) the model's shape sets it more than the points about the peak do.
  const Measured p0 = of_data_star(g0), p1 = of_data_star(g1);
  std::string all;
  for (const auto& [eps, g] : it->second) {
    all += fmt::format("{}eps_bar {}: {}", all.empty() ? "" : "; ", eps, show(of_data_star(*g)));
    if (fit_misses_its_data(*g)) all += fmt::format(" (the fit misses these data: chi2/dof = {:.3g})", *g->chi2_per_dof);
  }
  Verdict v{2, s, fmt::format("phi* at Ca = {} (where the data peak): {}", c.claim2_capillary, all),
            fmt::format("phi* (where the data show the maximum, claim 1's rule) at the largest eps_bar against eps_bar = 0 at {:.0f} %: reproduced if significantly higher, "
                        "or if the flux still rises significantly at the largest phi there (phi* beyond the range) while phi* at eps_bar = 0 lies significantly inside it; "
                        "not reproduced if significantly lower (or falling from the smallest phi). phi* is where the data peak: the vertex of the parabola through the highest inner point and its two neighbours, "
                        "its interval bootstrapped (not the fit's vertex, which the model's shape sets); the resolution bias of phi* is not measured and not allowed for",
                        100 * confidence),
            Outcome::not_resolved, {}, {}, {}};
  if (!e0.shown || !p0.ok()) {
    v.would_change = "a maximum shown at eps_bar = 0 (claim 1)";
    return v;
  }
  // A Ca group above the largest eps_bar judged, left out, would be the claim's largest.
  const auto above = left_out(j.runs.flux_fit, [&](const results::GroupCase& k) {
    return k.case_.capillary == c.claim2_capillary && k.case_.adhesion_energy > eps1;
  });
  v.measured += left_out_text(above, "phi");
  if (!above.empty()) {
    v.would_change = fmt::format("the runs that complete the {} groups at larger eps_bar", above.size());
    return v;
  }
  int sign = 0;
  if (e1.shown && p1.ok()) sign = compare(p1, p0);
  else if (e1.monotonic) sign = e1.rising ? (compare(p0, c1.x.back()) < 0 ? 1 : 0) : (compare(p0, c1.x.front()) > 0 ? -1 : 0);
  v.measured += e1.monotonic ? fmt::format(" (eps_bar {}: Qc/Q0 still {} at the end of the phi range)", eps1, e1.rising ? "rising" : "falling") : "";
  v.outcome = sign > 0 ? Outcome::reproduced : sign < 0 ? Outcome::not_reproduced : Outcome::not_resolved;
  if (sign == 0 && e1.shown && p1.ok()) {
    const Measured d = difference(p1, p0);
    const int n = seeds_needed(d.mean, d.err, seeds_of(std::min(fit_dof(g0), fit_dof(g1))));
    v.would_change = fmt::format("the shift {} would need {}", show(d), seeds_phrase(n));
    ask(v, g0, n);
    ask(v, g1, n);
  }
  return v;
}

Verdict optimal_adhesion_exists(const Judged& j) {
  const std::string s = "max Qc/Q0 is non-monotonic in eps_bar: it rises, peaks at an optimal eps_bar*, then falls; eps_bar* grows with Ca";
  const std::vector<results::FitGroup>* g = groups(j.pooled.adhesion_fit);
  if (!g || g->empty()) return missing(3, s, "no optimal-adhesion fit");
  const analysis::BiasRange& bias = j.runs.bias.flux_ratio;
  // The adhesion fit's data are the maxima where the data peak in phi (fit/optima.hpp): whether
  // a peak in eps_bar is shown is read on them, eps_bar* is the fit's; of a fit its data reject it
  // is the model's, left out of the comparison, and then the rise over every Ca cannot be shown.
  std::vector<std::pair<double, Measured>> stars;
  int shown = 0, beyond = 0, monotonic = 0, rejected = 0;
  std::string measured;
  // A peak in eps_bar not shown asks seeds of the hematocrit groups its maxima come from: the
  // two ends and the inner eps_bar nearest to being shown (as claim 1).
  const auto hematocrit_groups = by_ca_eps(j.pooled.flux_fit);
  std::vector<std::pair<const results::FitGroup*, int>> wanted;
  for (const results::FitGroup& x : *g) {
    const double ca = capillary(x);
    const Curve maxima = curve_of(x);
    const Extremum e = extremum_of(maxima, +1);
    if (!e.shown && e.best_candidate.ok() && hematocrit_groups.count(ca)) {
      const int needed = seeds_needed(e.best_candidate.mean, e.best_candidate.err, seeds_of(fit_dof(x)));
      for (const double eps : {maxima.x.front(), e.best_x, maxima.x.back()})
        if (const auto it = hematocrit_groups.at(ca).find(eps); it != hematocrit_groups.at(ca).end()) wanted.emplace_back(it->second, needed);
    }
    const Measured star = of_star(x);
    const bool misses = fit_misses_its_data(x);
    shown += e.shown;
    beyond += e.shown && !within_bias(e.excess, bias);
    monotonic += e.monotonic && !within_bias(e.end_excess, bias);
    rejected += e.shown && star.ok() && misses;
    if (e.shown && star.ok() && !misses) stars.emplace_back(ca, star);
    measured += fmt::format("{}Ca {}: {}", measured.empty() ? "" : "; ", ca,
                            star.ok() ? fmt::format("{} (eps_bar*/Ca = {:.3g})", show(star), star.mean / ca) : "no vertex");
    if (star.ok() && misses) measured += fmt::format(" (the fit misses its data: chi2/dof = {:.3g})", *x.chi2_per_dof);
    measured += e.shown ? fmt::format(", peak {:.0f} % above the nearer end", 100 * e.excess)
                : e.monotonic ? ", monotonic" : ", no peak shown by the data";
    std::string peaks;
    for (std::size_t k = 0; k < maxima.x.size(); ++k)
      peaks += fmt::format("{}{}: {:.3g} ± {:.2g}", peaks.empty() ? "" : ", ", maxima.x[k], maxima.y[k].mean, maxima.y[k].err);
    measured += " (max Qc/Q0 where the data peak, eps_bar " + peaks + ")";
  }
  std::sort(stars.begin(), stars.end(), [](auto& a, auto& b) { return a.first < b.first; });
  bool falls = false, grows = stars.size() >= 2;
  for (std::size_t k = 1; k < stars.size(); ++k) {
    falls = falls || compare(stars[k].second, stars[k - 1].second) < 0;
    grows = grows && compare(stars[k].second, stars[k - 1].second) >= 0;
  }
  grows = grows && rejected == 0 && compare(stars.back().second, stars.front().second) > 0;
  const auto n = static_cast<int>(g->size());
  // A (Ca, lambda) some of whose eps_bar maxima are still to come is not judged (fit/optima.hpp):
  // "every Ca" and the rise of eps_bar* over all of them cannot be shown while one is left out.
  const auto cut = left_out(j.runs.adhesion_fit, [](const results::GroupCase&) { return true; });
  measured += left_out_text(cut, "eps_bar");
  Verdict v{3, s, "eps_bar*: " + measured,
            fmt::format("at {:.0f} %: reproduced if every Ca's data show a maximum inside the eps_bar range (an inner point above both ends) exceeding the nearer end by more than the bias of Qc/Q0, "
                        "and eps_bar* rises significantly from the lowest to the highest Ca without a significant fall; "
                        "not reproduced if some Ca's max Qc/Q0 is significantly monotonic in eps_bar by more than the bias, or eps_bar* falls significantly from one Ca to the next; "
                        "an eps_bar* whose fit misses its data (chi^2 beyond its {:.0f} % quantile) is the model's and not compared",
                        100 * confidence, 100 * confidence),
            Outcome::not_resolved, {}, {}, {}};
  if (beyond == n && grows && cut.empty()) v.outcome = Outcome::reproduced;
  else if (monotonic > 0 || falls) v.outcome = Outcome::not_reproduced;
  else if (!cut.empty()) v.would_change = fmt::format("the runs that complete the {} Ca left out", cut.size());
  else if (shown == n && grows) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("Qc/Q0", bias);
  } else if (rejected > 0 && shown == n)
    v.would_change = fmt::format("a fit that follows the data about the peak at {} Ca", rejected);
  else
    v.would_change = fmt::format("{} of {} Ca show a maximum; more seeds or more eps_bar points at the others", shown, n);
  for (const auto& [group, needed] : wanted) ask(v, *group, needed);
  return v;
}

Verdict adhesion_lifts_flux(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("Without adhesion the smallest max Qc/Q0 is about {}; adhesion lifts it to about {} (Ca = {}, eps_bar ~ {}): "
                                    "+{:.0f} % (results), +{:.0f} % (introduction)",
                                    c.smallest_max_flux, c.best_adhesive_max_flux, c.gain_capillary, c.gain_adhesion,
                                    100 * c.gain_results, 100 * c.gain_introduction);
  const auto m = by_ca_eps(j.pooled.flux_fit);
  const auto max_of = [](const results::FitGroup& g) { return of_extreme(g); };
  Measured smallest, best;
  double smallest_ca = NAN, best_ca = NAN, best_eps = NAN;
  for (const auto& [ca, by_eps] : m)
    for (const auto& [eps, g] : by_eps) {
      const Measured v = max_of(*g);
      if (!v.ok()) continue;
      if (eps == 0 && !(v.mean >= smallest.mean)) smallest = v, smallest_ca = ca;
      if (eps > 0 && !(v.mean <= best.mean)) best = v, best_ca = ca, best_eps = eps;
    }
  const auto ca25 = m.find(c.gain_capillary);
  if (!smallest.ok() || ca25 == m.end() || !ca25->second.count(0.0))
    return missing(4, s, fmt::format("maxima without adhesion, at Ca = {} among them", c.gain_capillary));
  const results::FitGroup* near = nullptr;
  for (const auto& [eps, g] : ca25->second)
    if (eps > 0 && max_of(*g).ok() &&
        (!near || std::abs(eps - c.gain_adhesion) < std::abs(adhesion(*near) - c.gain_adhesion)))
      near = g;
  const Measured none = max_of(*ca25->second.at(0.0));
  if (!near || !none.ok() || !best.ok()) return missing(4, s, fmt::format("adhesive maxima at Ca = {}", c.gain_capillary));
  const Measured with = max_of(*near);
  const Measured gain = relative_change(with, none), cross = relative_change(best, smallest);
  const analysis::BiasRange& bias = j.runs.bias.flux_ratio;
  const double w = bias.measured() ? bias.width() : 0;

  // The level against the seed's, the bias allowed for: the converged value lies in
  // [lo / (1 + hi_bias), hi / (1 + lo_bias)].
  const Interval level = interval(smallest);
  const Interval level_corrected = bias.measured() ? Interval{level.lo / (1 + bias.hi), level.hi / (1 + bias.lo)} : level;
  const auto outside = [](const Interval& i, double target, double tol) { return i.hi < target - tol || i.lo > target + tol; };
  const bool level_consistent = std::abs(smallest.mean - c.smallest_max_flux) <= c.smallest_max_tolerance;
  const bool level_excluded = outside(level_corrected, c.smallest_max_flux, c.smallest_max_tolerance);
  const bool level_excluded_raw = outside(level, c.smallest_max_flux, c.smallest_max_tolerance);

  struct Reading {
    const char* name;
    Measured gain;
    double target;
  };
  const Reading readings[] = {{"introduction", gain, c.gain_introduction},
                              {"results", gain, c.gain_results},
                              {"cross-Ca", cross, c.best_adhesive_max_flux / c.smallest_max_flux - 1}};
  bool consistent = false, consistent_but_bias = false, all_excluded = true, all_excluded_raw = true;
  for (const Reading& r : readings) {
    const Interval i = interval(r.gain);
    const bool fits = std::abs(r.gain.mean - r.target) <= c.gain_tolerance && compare(r.gain, 0.0) > 0;
    consistent = consistent || (fits && r.gain.mean > w);
    consistent_but_bias = consistent_but_bias || fits;
    all_excluded = all_excluded && (i.hi + w < r.target - c.gain_tolerance || i.lo - w > r.target + c.gain_tolerance);
    all_excluded_raw = all_excluded_raw && outside(i, r.target, c.gain_tolerance);
  }
  Verdict v{4, s,
            fmt::format("smallest max Qc/Q0 without adhesion {} (Ca = {}); at Ca = {}: {} at eps_bar = 0, {} at eps_bar = {}: gain {}; "
                        "cross-Ca (best adhesive max {} at Ca = {}, eps_bar = {}, over the smallest without): {}",
                        show(smallest), smallest_ca, c.gain_capillary, show(none), show(with), adhesion(*near), show_percent(gain),
                        show(best), best_ca, best_eps, show_percent(cross)),
            fmt::format("intervals at {:.0f} %; the level consistent if within {} of {}, excluded if its interval, widened by the bias of Qc/Q0, lies beyond that; "
                        "a gain reading (+{:.0f} % and +{:.0f} % at Ca = {}, the eps_bar nearest {}; +{:.0f} % cross-Ca) consistent if within {:.0f} points of it, "
                        "significantly positive and larger than the bias width, excluded if its interval, widened by the bias width, lies more than {:.0f} points away; "
                        "reproduced if the level and one reading are consistent; not reproduced if the level or every reading is excluded",
                        100 * confidence, c.smallest_max_tolerance, c.smallest_max_flux, 100 * c.gain_introduction, 100 * c.gain_results,
                        c.gain_capillary, c.gain_adhesion, 100 * (c.best_adhesive_max_flux / c.smallest_max_flux - 1),
                        100 * c.gain_tolerance, 100 * c.gain_tolerance),
            Outcome::not_resolved, {}, {}, {}};
  // The smallest maximum and the best adhesive one range over every group: none may be missing.
  const auto cut = left_out(j.runs.flux_fit, [](const results::GroupCase&) { return true; });
  v.measured += left_out_text(cut, "phi");
  if (!cut.empty()) v.would_change = fmt::format("the runs that complete the {} groups left out", cut.size());
  else if (level_excluded || all_excluded) v.outcome = Outcome::not_reproduced;
  else if (level_consistent && consistent) v.outcome = Outcome::reproduced;
  else if (level_excluded_raw || all_excluded_raw || (level_consistent && consistent_but_bias)) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("Qc/Q0", bias);
  } else {
    const int n = seeds_needed(c.gain_tolerance, gain.err, seeds_of(gain.dof));
    v.would_change = fmt::format("the Ca = {} gain's error {:.0f} points would need {} to fall below the {:.0f}-point tolerance",
                                 c.gain_capillary, 100 * gain.err, seeds_phrase(n), 100 * c.gain_tolerance);
    ask(v, *ca25->second.at(0.0), n);
    ask(v, *near, n);
  }
  return v;
}

}  // namespace rbc::claims
