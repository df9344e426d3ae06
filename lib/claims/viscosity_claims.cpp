// Claims 5-7: the viscosity against adhesion and against the capillary number.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "claims/checks.hpp"
#include "claims/criteria.hpp"
#include "claims/curve.hpp"
#include "claims/select.hpp"

namespace rbc::claims {
namespace {


}  // namespace

Verdict adhesion_lowers_then_raises_viscosity(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("Over a wide phi range adhesion first lowers [eta], then raises it; the minimum lies up to about {:.0f} % below [eta] without adhesion",
                                    100 * c.viscosity_gap);
  // [eta] per (Ca, phi) and eps_bar.
  std::map<std::pair<double, double>, std::map<double, Measured>> eta;
  std::map<std::pair<double, double>, std::map<double, const results::Average*>> point;  // the same, its pooled point
  for (const results::Average& a : j.pooled.flux_runs) {
    eta[{capillary(a), std::round(a.hematocrit * 100) / 100}][adhesion(a)] = of_average(a, a.normalized_viscosity);
    point[{capillary(a), std::round(a.hematocrit * 100) / 100}][adhesion(a)] = &a;
  }
  // Seeds that would show a dip the means draw (the lowest adhesive [eta] below eps_bar = 0,
  // the largest above it) but the seeds do not: the weaker of its two steps, of its three points.
  std::vector<std::pair<const results::Average*, int>> wanted;
  const analysis::BiasRange& bias = j.runs.bias.viscosity;
  // A point some of whose eps_bar are still to come (the viscosity fit left its group out) is
  // not judged: its dip or its monotonic rise may be a cut range's.
  const auto to_come = [](double ca, double phi) {
    return [=](const results::GroupCase& k) {
      return k.case_.capillary == ca && k.hematocrit && std::abs(std::round(*k.hematocrit * 100) / 100 - phi) < 1e-9;
    };
  };
  const auto cut = left_out(j.runs.viscosity_fit, [](const results::GroupCase& k) { return k.case_.viscosity_contrast == 1; });
  int judged = 0, pattern = 0, pattern_beyond = 0, monotonic = 0;
  Measured gap;  // the largest (eta(0) - eta_min) / eta(0) of the points that dip and rise
  std::string gap_at;
  for (const auto& [key, by_eps] : eta) {
    if (!by_eps.count(0.0) || by_eps.size() < 3) continue;
    if (!left_out(j.runs.viscosity_fit, to_come(key.first, key.second)).empty()) continue;
    ++judged;
    const Measured zero = by_eps.at(0.0), last = by_eps.rbegin()->second;
    Measured low = last;
    for (const auto& [eps, v] : by_eps)
      if (eps > 0 && v.mean < low.mean) low = v;
    const bool dips = compare(low, zero) < 0 && compare(last, low) > 0;
    if (!dips && low.mean < zero.mean && last.mean > low.mean) {
      const auto& at = point[key];
      const results::Average* lowest = nullptr;
      for (const auto& [eps, v] : by_eps)
        if (eps > 0 && v.mean == low.mean && !lowest) lowest = at.at(eps);
      const results::Average *first = at.at(0.0), *end = at.rbegin()->second;
      const Measured down = difference(zero, low), up = difference(last, low);
      const int seeds = static_cast<int>(std::min({first->seeds.size(), lowest->seeds.size(), end->seeds.size()}));
      const int n1 = seeds_needed(down.mean, down.err, seeds), n2 = seeds_needed(up.mean, up.err, seeds);
      const int n = n1 < 0 || n2 < 0 ? -1 : std::max(n1, n2);
      for (const results::Average* a : {first, lowest, end}) wanted.emplace_back(a, n);
    }
    const Measured depth{-relative_change(low, zero).mean, relative_change(low, zero).err, relative_change(low, zero).dof};
    pattern += dips;
    pattern_beyond += dips && !within_bias(depth.mean, bias);
    if (dips && !(depth.mean <= gap.mean)) {
      gap = depth;
      gap_at = fmt::format("Ca {}, phi {}", key.first, key.second);
    }
    // Monotonic: no significant step against the trend, the ends significantly apart, beyond the bias.
    bool up = true, down = true;
    const Measured* prev = nullptr;
    for (const auto& [eps, v] : by_eps) {
      if (prev) {
        up = up && compare(v, *prev) >= 0;
        down = down && compare(v, *prev) <= 0;
      }
      prev = &v;
    }
    const int ends = compare(last, zero);
    monotonic += ((up && ends > 0) || (down && ends < 0)) && !within_bias(std::abs(last.mean / zero.mean - 1), bias);
  }
  if (judged == 0) return missing(5, s, "flux-hematocrit averages with eps_bar = 0 and two adhesive eps_bar");
  const double w = bias.measured() ? bias.width() : 0;
  // The points left out count against either reading: the share is of every point.
  const auto points = static_cast<double>(judged + static_cast<int>(cut.size()));
  Verdict v{5, s,
            fmt::format("{} of {} (Ca, phi) points dip below eps_bar = 0 and rise after (significantly; {} by more than the bias), {} monotonic; "
                        "largest dip {} at {}{}",
                        pattern, judged, pattern_beyond, monotonic, gap.ok() ? show_percent(gap) : "none", gap_at.empty() ? "-" : gap_at,
                        left_out_text(cut, "eps_bar")),
            fmt::format("per (Ca, phi) at {:.0f} %: a dip is the smallest adhesive [eta] significantly below eps_bar = 0 with the largest eps_bar significantly above it; "
                        "reproduced if at least {:.0f} % of the points dip by more than the bias of [eta] and the largest dip is within {:.0f} points of {:.0f} %; "
                        "not reproduced if at least {:.0f} % of the points are monotonic in eps_bar (no significant step against the trend, the ends significantly and beyond the bias apart), "
                        "or the largest dip's interval, widened by the bias width, lies more than {:.0f} points below {:.0f} %",
                        100 * confidence, 100 * c.wide_share, 100 * c.gap_tolerance, 100 * c.viscosity_gap, 100 * c.wide_share,
                        100 * c.gap_tolerance, 100 * c.viscosity_gap),
            Outcome::not_resolved, {}, {}, {}};
  // The largest dip is every point's largest: a point left out may hold a deeper one.
  const bool gap_short = cut.empty() && gap.ok() && interval(gap).hi + w < c.viscosity_gap - c.gap_tolerance;
  if (monotonic >= c.wide_share * points || gap_short) v.outcome = Outcome::not_reproduced;
  else if (!cut.empty()) v.would_change = fmt::format("the runs that complete the {} points left out", cut.size());
  else if (pattern_beyond >= c.wide_share * judged && std::abs(gap.mean - c.viscosity_gap) <= c.gap_tolerance)
    v.outcome = Outcome::reproduced;
  else if (pattern >= c.wide_share * judged) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("[eta]", bias);
  } else
    v.would_change = fmt::format("{} of the {} points needed show the dip; more seeds", pattern,
                                 static_cast<int>(std::ceil(c.wide_share * judged)));
  for (const auto& [a, n] : wanted) ask(v, *a, n);
  return v;
}

Verdict dense_viscosity_minimum(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("At phi = {}, [eta](eps_bar) has a minimum whose position depends on Ca", c.dense_hematocrit);
  const results::OptimumFit& fit = j.pooled.viscosity_fit;
  const analysis::BiasRange& bias = j.runs.bias.viscosity;
  std::vector<std::pair<double, Measured>> minima;
  std::string measured;
  int count = 0, shown = 0, beyond = 0, monotonic = 0;
  // A minimum not shown asks seeds of its group's ends and its inner point nearest to being
  // shown (as claim 1's maximum), as many as would show it: the group's points are the pooled
  // points at its Ca, lambda and phi.
  std::vector<std::pair<const results::Average*, int>> wanted;
  const auto pooled_at = [&](const results::FitGroup& g, double eps) -> const results::Average* {
    for (const results::Average& a : j.pooled.flux_runs)
      if (capillary(a) == capillary(g) && contrast(a) == contrast(g) && std::abs(adhesion(a) - eps) <= 1e-9 * eps &&
          std::abs(a.hematocrit - *g.key.hematocrit) < 5e-4)
        return &a;
    return nullptr;
  };
  for (const results::FitGroup& x : fit.groups) {
      if (!x.key.hematocrit || std::abs(*x.key.hematocrit - c.dense_hematocrit) > 0.01) continue;
      ++count;
      const Extremum e = extremum_of(curve_of(x), -1);
      if (!e.shown && e.best_candidate.ok()) {
        const double dof = fit_dof(x);
        const int n = seeds_needed(e.best_candidate.mean, e.best_candidate.err, std::isfinite(dof) ? static_cast<int>(dof) + 1 : 1);
        for (const double eps : {x.data.front().x, e.best_x, x.data.back().x})
          if (const results::Average* a = pooled_at(x, eps)) wanted.emplace_back(a, n);
      }
      // Where the data dip, not the fit's vertex: a well narrower than the quadratic in ln eps_bar
      // puts that vertex where the model's shape does (as claim 2's phi*).
      const Measured star = of_data_star(x);
      shown += e.shown;
      beyond += e.shown && !within_bias(e.excess, bias);
      monotonic += e.monotonic && !within_bias(e.end_excess, bias);
      if (e.shown && star.ok()) minima.emplace_back(capillary(x), star);
      measured += fmt::format("{}Ca {}: {} ({}{})", measured.empty() ? "" : "; ", capillary(x), star.ok() ? show(star) : "no dip inside the range",
                              e.shown ? fmt::format("minimum {:.0f} % below the nearer end", 100 * e.excess)
                              : e.monotonic ? "monotonic" : "no minimum shown by the data",
                              fit_misses_its_data(x) ? fmt::format("; the fit misses its data: chi2/dof = {:.3g}", *x.chi2_per_dof) : "");
    }
  // A Ca at phi = 0.46 some of whose eps_bar are still to come is not judged; "every Ca" then
  // cannot be shown.
  const auto cut = left_out(fit, [&](const results::GroupCase& k) {
    return k.hematocrit && std::abs(*k.hematocrit - c.dense_hematocrit) <= 0.01;
  });
  measured += left_out_text(cut, "eps_bar");
  if (count == 0) return missing(6, s, fmt::format("a minimal-viscosity fit at phi = {}{}", c.dense_hematocrit, left_out_text(cut, "eps_bar")));
  bool differs = false;
  for (std::size_t a = 0; a < minima.size(); ++a)
    for (std::size_t b = a + 1; b < minima.size(); ++b) differs = differs || compare(minima[a].second, minima[b].second) != 0;
  Verdict v{6, s, "eps_bar of minimal [eta], where the data dip: " + measured,
            fmt::format("at {:.0f} %: reproduced if every Ca's data show a minimum (an inner point below both ends) deeper than the bias of [eta] and two Ca's eps_bar* differ significantly "
                        "(eps_bar* where the data dip: the vertex, in ln eps_bar, of the parabola through the lowest inner point and its two neighbours, its interval bootstrapped); "
                        "not reproduced if some Ca's [eta] is significantly monotonic in eps_bar (an end below every other point) by more than the bias",
                        100 * confidence),
            Outcome::not_resolved, {}, {}, {}};
  if (beyond == count && differs && cut.empty()) v.outcome = Outcome::reproduced;
  else if (monotonic > 0) v.outcome = Outcome::not_reproduced;
  else if (!cut.empty()) v.would_change = fmt::format("the runs that complete the {} Ca left out", cut.size());
  else if (shown == count && differs) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("[eta]", bias);
  } else
    v.would_change = fmt::format("{} of {} Ca show a minimum{}; more seeds", shown, count, differs ? "" : ", no two eps_bar* apart");
  for (const auto& [a, n] : wanted) ask(v, *a, n);
  return v;
}

namespace {

struct SweepPoint {
  double lambda, eps, ca;
};

bool at(const results::Average& r, const SweepPoint& p) { return contrast(r) == p.lambda && adhesion(r) == p.eps && capillary(r) == p.ca; }

// eta_eff/eta0 at a minus at b, seed by seed: seed k starts every point of the sweep from the
// same arrangement (the placement depends on the seed and the channel alone), so a seed's
// spread carries from point to point and its own differences say more than the pooled ends.
// The mean difference with its error and dof n - 1; not measured below two seeds with both.
Measured paired(const std::vector<results::Average>& runs, SweepPoint a, SweepPoint b) {
  std::map<long, std::pair<double, double>> pairs;
  for (const results::Average& r : runs) {
    if ((!at(r, a) && !at(r, b)) || !r.relative_viscosity) continue;
    auto& [va, vb] = pairs.try_emplace(r.case_.seed, NAN, NAN).first->second;
    (at(r, a) ? va : vb) = r.relative_viscosity->mean;
  }
  std::vector<double> d;
  for (const auto& [seed, v] : pairs)
    if (std::isfinite(v.first) && std::isfinite(v.second)) d.push_back(v.first - v.second);
  if (d.size() < 2) return {};
  const double n = static_cast<double>(d.size());
  double mean = 0, var = 0;
  for (const double x : d) mean += x / n;
  for (const double x : d) var += (x - mean) * (x - mean) / (n - 1);
  return {mean, std::sqrt(var / n), n - 1};
}

}  // namespace

Verdict shear_thinning(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = "Shear thinning: eta_eff falls with Ca; at lambda = 1 the curves for different eps_bar merge at high Ca, at lambda = 10 they do not";
  std::map<double, std::map<double, std::map<double, Measured>>> m;  // lambda -> eps_bar -> Ca
  std::map<double, std::map<double, std::map<double, const results::Average*>>> point;  // the same, its pooled point
  for (const results::Average& r : j.pooled.capillary_runs) {
    const Measured v = of_average(r, r.relative_viscosity);
    if (v.ok()) m[contrast(r)][adhesion(r)][capillary(r)] = v, point[contrast(r)][adhesion(r)][capillary(r)] = &r;
  }
  // Seeds that would show what is not shown yet, if it stayed as measured: a curve's fall, a
  // lambda = 1 curve's merging (its interval within the margin); of the two points compared.
  std::vector<std::pair<const results::Average*, int>> wanted;
  const auto want = [&](const results::Average* a, const results::Average* b, double effect, double err) {
    const int n = seeds_needed(effect, err, static_cast<int>(std::min(a->seeds.size(), b->seeds.size())));
    wanted.emplace_back(a, n);
    wanted.emplace_back(b, n);
  };
  if (!m.count(1.0)) return missing(7, s, "the Ca sweep for lambda = 1");
  const analysis::BiasRange& bias = j.runs.bias.viscosity;
  int curves = 0, thinning = 0, thinning_beyond = 0, thickening = 0, merged = 0, adhesive1 = 0, apart1 = 0, apart10 = 0, apart10_any = 0;
  std::string measured;
  for (const auto& [lambda, by_eps] : m) {
    double top = 0;
    for (const auto& [eps, by_ca] : by_eps) top = std::max(top, by_ca.rbegin()->first);
    const bool has_zero = by_eps.count(0.0) && by_eps.at(0.0).count(top);
    std::string values;
    for (const auto& [eps, by_ca] : by_eps) {
      if (by_ca.size() < 2) continue;
      ++curves;
      const Measured &low = by_ca.begin()->second, &high = by_ca.rbegin()->second;
      const double lo_ca = by_ca.begin()->first, hi_ca = by_ca.rbegin()->first;
      const int cmp = compare(low, high);
      const bool big = !within_bias(std::abs(high.mean / low.mean - 1), bias);
      thinning += cmp > 0;
      thinning_beyond += cmp > 0 && big;
      thickening += cmp < 0 && big;
      values += fmt::format("{}eps_bar {}: {} at Ca = {} to {} at Ca = {}", values.empty() ? "" : ", ", eps, show(low), lo_ca, show(high), hi_ca);
      const Measured fall = paired(j.runs.capillary_runs, {lambda, eps, lo_ca}, {lambda, eps, hi_ca});
      if (fall.ok()) values += fmt::format(" (fall paired by seed {})", show(fall));
      const results::Average *low_point = point[lambda][eps][lo_ca], *high_point = point[lambda][eps][hi_ca];
      if (cmp == 0) {
        const Measured d = difference(low, high);  // as compared (the paired fall is shown, not judged)
        want(low_point, high_point, d.mean, d.err);
      }
      if (eps > 0 && hi_ca == top && has_zero) {
        const Measured gap = relative_change(high, by_eps.at(0.0).at(top));
        const Interval i = interval(gap);
        // Apart: the interval lies wholly outside the merging margin (so a curve is never both
        // merged and apart), by more than the bias.
        const bool apart = compare(high, by_eps.at(0.0).at(top)) != 0;
        const bool outside = i.lo > c.merge_tolerance || i.hi < -c.merge_tolerance;
        const bool apart_big = outside && !within_bias(std::abs(gap.mean), bias);
        if (lambda == 1.0) {
          ++adhesive1;
          const bool merges = i.lo >= -c.merge_tolerance && i.hi <= c.merge_tolerance;
          merged += merges;
          apart1 += apart_big;
          if (!merges && !outside && std::abs(gap.mean) < c.merge_tolerance)
            want(high_point, point[lambda][0.0][top], c.merge_tolerance - std::abs(gap.mean), gap.err);
        } else {
          apart10 += apart_big;
          apart10_any += apart;
        }
        values += fmt::format(" (at Ca = {} against eps_bar = 0: {})", top, show_percent(gap));
      }
    }
    measured += fmt::format("{}lambda = {}, eta_eff/eta0: {}", measured.empty() ? "" : "; ", lambda, values);
  }
  // The seed's other contrast is lambda = 10; any contrast above 1 plays its part here.
  const bool contrast_run = m.size() > 1;
  if (!contrast_run) measured += "; lambda = 10 not run";
  measured = fmt::format("{} of {} (lambda, eps_bar) curves fall significantly from the smallest to the largest Ca ({} by more than the bias), {} rise; ",
                         thinning, curves, thinning_beyond, thickening) + measured;
  Verdict v{7, s, measured,
            fmt::format("at {:.0f} %: reproduced if every curve falls significantly and by more than the bias of eta_eff (bounded by that of [eta]) from the smallest to the largest Ca, "
                        "every lambda = 1 adhesive curve's interval at the largest Ca lies within {:.0f} % of the curve without adhesion, "
                        "and some lambda = 10 adhesive curve's interval lies beyond that margin, by more than the bias; "
                        "not reproduced if a curve rises significantly by more than the bias, or a lambda = 1 adhesive curve's interval at the largest Ca lies beyond that margin, by more than the bias",
                        100 * confidence, 100 * c.merge_tolerance),
            Outcome::not_resolved, {}, {}, {}};
  // Points still to come: every curve is not shown yet, and where a lambda's largest Ca is among
  // them, the curves are compared at a Ca that is not the largest.
  const auto to_come = points_to_come(j.runs.capillary_runs, j.runs.capillary_pending);
  bool top_to_come = false;
  for (const results::Average* p : to_come) {
    double top = 0;
    if (m.count(contrast(*p)))
      for (const auto& [eps, by_ca] : m.at(contrast(*p))) top = std::max(top, by_ca.rbegin()->first);
    top_to_come = top_to_come || capillary(*p) > top;
  }
  v.measured += to_come_text(to_come);
  for (const auto& [a, n] : wanted) ask(v, *a, n);
  const bool merge1 = adhesive1 > 0 && merged == adhesive1;
  if (thinning_beyond == curves && merge1 && apart10 > 0 && to_come.empty()) v.outcome = Outcome::reproduced;
  else if (thickening > 0 || (apart1 > 0 && !top_to_come)) v.outcome = Outcome::not_reproduced;
  else if (!to_come.empty()) v.would_change = fmt::format("the {} points still to come", to_come.size());
  else if (thinning == curves && merge1 && apart10_any > 0) {
    v.qualifier = "at this resolution";
    v.would_change = "a finer R0: " + bias_text("eta_eff (bounded by [eta]'s)", bias);
  } else
    v.would_change = fmt::format("{} of {} curves thin significantly, {} of {} lambda = 1 curves shown merged{}; more seeds",
                                 thinning, curves, merged, adhesive1, contrast_run ? "" : ", lambda = 10 to run");
  return v;
}

}  // namespace rbc::claims
