// Claims 8 and 10: whether aggregates break up, judged run by run on their break-up counts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "claims/checks.hpp"
#include "claims/criteria.hpp"
#include "claims/select.hpp"

namespace rbc::claims {
namespace {

using Runs = std::vector<const results::Average*>;

// The break-up rate of one point's runs (its seeds): the mean of the runs' rates N/S. Its error
// is the larger of the seeds' own (their spread over sqrt(runs), dof runs - 1) and the counting
// error of the point's count: the runs are replicas, so their counts add, and N break-ups in
// all over S strain units in all bound the rate by the exact (Garwood) Poisson limit U(N)/S at
// the judge's level; the error is the one that puts the interval's upper end there, (U(N) -
// N)/(z S). None in S strain units does not exclude a rate of 3.7/S (U(0) at 97.5 %). Flooring
// each run's count at one instead would count n events where none happened.
struct BreakUps {
  Measured rate;
  double spread = 0;  ///< the seeds' error of the mean rate (their sd over sqrt(runs))
  double events = 0, strain = 0, shortest = INFINITY;
  bool aggregated = true;  ///< some run has aggregates (a measured aggregated fraction above zero)
  std::size_t runs = 0;
};

// The rate's estimate from its parts: the seeds' error where it exceeds the counting error.
Measured rate_of(double mean, double spread, double runs, double events, double strain) {
  const double counting = (poisson_upper(events) - events) / (t_quantile(INFINITY) * strain);
  return spread > counting ? Measured{mean, spread, runs - 1} : Measured{mean, counting};
}

BreakUps breakups_of(const Runs& runs) {
  BreakUps b;
  std::vector<double> rates;
  bool measured = false, any = false;
  for (const results::Average* a : runs) {
    const double S = a->steady_span(), r = *a->aggregation.breakups_per_strain;
    if (const auto& f = a->aggregation.aggregated_fraction) measured = true, any = any || f->mean > 0;
    rates.push_back(r);
    b.events += std::round(r * S);  // the run's rate is its count over S (run/average.cpp)
    b.strain += S;
    b.shortest = std::min(b.shortest, S);
  }
  b.runs = runs.size();
  b.aggregated = !measured || any;
  if (runs.empty()) return b;
  const double n = static_cast<double>(runs.size());
  double mean = 0, var = 0;
  for (const double r : rates) mean += r / n;
  for (const double r : rates) var += n > 1 ? (r - mean) * (r - mean) / (n - 1) : 0;
  b.spread = std::sqrt(var / n);
  b.rate = rate_of(mean, b.spread, n, b.events, b.strain);
  return b;
}

bool counted(const results::Average& a) { return a.aggregation.breakups_per_strain.has_value(); }

double phi_of(const results::Average& a) { return std::round(a.hematocrit * 100) / 100; }

// The runs of (Ca, lambda, phi) at eps_bar.
Runs select(const std::vector<results::Average>& runs, double ca, double lambda, double phi, double eps) {
  Runs out;
  for (const results::Average& a : runs)
    if (counted(a) && capillary(a) == ca && contrast(a) == lambda && std::abs(phi_of(a) - phi) < 0.005 && std::abs(adhesion(a) - eps) < 1e-6)
      out.push_back(&a);
  return out;
}

// Where "reversible" begins for a point: a fraction of its bonds-free rate when the point has
// eps_bar = 0 runs, else the fixed rate (criteria.hpp).
struct Threshold {
  double central, lo, hi;
  std::string basis;
};

Threshold threshold_for(const Criteria& c, const Runs& baseline) {
  if (baseline.empty())
    return {c.reversible_rate, c.rate_low, c.rate_high, fmt::format("fixed {} a strain unit", c.reversible_rate)};
  const BreakUps b = breakups_of(baseline);
  const Interval i = interval(b.rate);
  // A bonds-free rate not significantly above zero (dilute cells that rarely meet) fixes no
  // fraction of itself: the range would reach zero, and no rate could lie below it. The fixed
  // threshold then holds.
  if (!(i.lo > 0))
    return {c.reversible_rate, c.rate_low, c.rate_high,
            fmt::format("fixed {} a strain unit: the bonds-free rate, {} break-ups in {:.3g} strain units, is not significantly above zero",
                        c.reversible_rate, b.events, b.strain)};
  return {c.reversible_fraction * b.rate.mean, c.fraction_low * std::max(i.lo, 0.0), c.fraction_high * i.hi,
          fmt::format("1/{:.0f} of {:.3g} without bonds", 1 / c.reversible_fraction, b.rate.mean)};
}

enum class Kind { reversible, irreversible, open };

// The seeds at which an open point's interval would clear the threshold's range on the side of
// its central value the rate lies, if the rate, the seeds' spread and the count per seed stayed
// as measured (the threshold taken as it is); -1 where no number up to 64 would.
int seeds_to_decide(const BreakUps& b, const Threshold& t) {
  const double n = static_cast<double>(b.runs);
  for (int k = static_cast<int>(b.runs) + 1; k <= 64; ++k) {
    const double f = k / n;
    const Interval i = interval(rate_of(b.rate.mean, b.spread / std::sqrt(f), k, b.events * f, b.strain * f));
    if (b.rate.mean < t.central ? i.hi < t.lo && b.aggregated : i.lo > t.hi) return k;
  }
  return -1;
}

struct Judgement {
  Kind kind = Kind::open;
  bool leans_reversible = false;  ///< open, but above the central threshold (flips within the range)
  bool leans_irreversible = false;
  std::string text;
};

Judgement judge(const BreakUps& b, const Threshold& t) {
  const Interval i = interval(b.rate);
  Judgement j;
  // No break-up where no aggregate ever formed says nothing of their bonds: not irreversible.
  j.kind = i.lo > t.hi ? Kind::reversible : i.hi < t.lo && b.aggregated ? Kind::irreversible : Kind::open;
  j.leans_reversible = j.kind == Kind::open && i.lo > t.central;
  j.leans_irreversible = j.kind == Kind::open && i.hi < t.central;
  j.text = fmt::format("{} ({} break-ups in {:.3g} strain units, {} runs{}) against {:.3g} [{:.3g}, {:.3g}] ({})", show(b.rate), b.events,
                       b.strain, b.runs, b.aggregated ? "" : ", no aggregate formed", t.central, t.lo, t.hi, t.basis);
  return j;
}

// "; the nearest to a verdict would need N seeds (its point)" over the open points and the seeds
// each would need (-1: more than 64).
std::string nearest_text(const std::vector<std::pair<const results::Average*, int>>& open) {
  const std::pair<const results::Average*, int>* best = nullptr;
  for (const auto& p : open)
    if (p.second > 0 && (!best || p.second < best->second)) best = &p;
  if (!best) return open.empty() ? "" : "; none would be decided by 64 seeds a point at this run length";
  const results::Average& a = *best->first;
  return fmt::format("; the nearest to a verdict, Ca {}, eps_bar {}, phi {:.2f}, would need {} seeds", capillary(a), adhesion(a), phi_of(a),
                     best->second);
}

std::string threshold_criterion(const Criteria& c) {
  return fmt::format(
      "a point is reversible when its break-up rate's interval lies above the threshold's plausible range, irreversible when below it and aggregates formed (a run's aggregated fraction above zero): "
      "the threshold is a constant we chose (the seed gives none), 1/{:.0f} of the rate at which clusters counted by the same threshold break up without bonds "
      "(the point's eps_bar = 0 runs), plausible from 1/{:.0f} to 1/{:.0f} of that rate's interval, or {} [{}, {}] a strain unit without a baseline or where it is not significantly above zero; "
      "rates over each run's steady part (at least {} strain units), with the larger of the seeds' spread and the counting error of the point's count (its upper end the exact Poisson limit: none in S strain units in all allows 3.7/S), at {:.0f} %",
      1 / c.reversible_fraction, 1 / c.fraction_low, 1 / c.fraction_high, c.reversible_rate, c.rate_low, c.rate_high,
      c.min_steady_strain, 100 * confidence);
}

}  // namespace

Verdict lambda_ten_aggregates_persist(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = "At lambda = 10 aggregates do not break up, even at physiological eps_bar, and the cell flux drops sharply";
  const auto l10 = by_ca_eps(j.pooled.lambda10_fit), l1 = by_ca_eps(j.pooled.flux_fit);
  std::map<std::string, Runs> points;
  for (const auto& [key, runs] : points_of(j.runs.lambda10_runs))
    if (adhesion(*runs.front()) > 0 && counted(*runs.front())) points[key] = runs;
  if (!l10.count(c.gain_capillary) || !l1.count(c.gain_capillary) || points.empty())
    return missing(8, s, fmt::format("lambda = 10 runs and fits at Ca = {}", c.gain_capillary));
  int reversible = 0, irreversible = 0, leaning = 0, unaggregated = 0;
  double shortest = INFINITY;
  std::string worst;
  double worst_lo = -INFINITY;
  std::vector<std::pair<const results::Average*, int>> open;  // with the seeds that would decide them
  for (const auto& [key, runs] : points) {
    const results::Average& a = *runs.front();
    const BreakUps b = breakups_of(runs);
    shortest = std::min(shortest, b.shortest);
    // A point where no aggregate formed has no bonds to judge: not one of "every point".
    if (!b.aggregated && b.events == 0) {
      ++unaggregated;
      continue;
    }
    const Threshold t = threshold_for(c, select(j.runs.lambda10_runs, capillary(a), contrast(a), phi_of(a), 0.0));
    const Judgement k = judge(b, t);
    if (k.kind == Kind::open) open.emplace_back(&a, seeds_to_decide(b, t));
    reversible += k.kind == Kind::reversible;
    irreversible += k.kind == Kind::irreversible;
    leaning += k.leans_reversible;
    if (interval(b.rate).lo > worst_lo) {
      worst_lo = interval(b.rate).lo;
      worst = fmt::format("Ca {}, eps_bar {}, phi {:.2f}: {}", capillary(a), adhesion(a), phi_of(a), k.text);
    }
  }
  int lower = 0, higher = 0, pairs = 0;
  for (const auto& [eps, g] : l10.at(c.gain_capillary)) {
    if (!l1.at(c.gain_capillary).count(eps)) continue;
    const results::FitGroup& g1 = *l1.at(c.gain_capillary).at(eps);
    const Measured a = of_extreme(*g), b = of_extreme(g1);
    if (!a.ok() || !b.ok()) continue;
    ++pairs;
    lower += compare(a, b) < 0;
    higher += compare(a, b) > 0;
  }
  const auto n = static_cast<int>(points.size()) - unaggregated;
  Verdict v{8, s,
            fmt::format("{} of {} adhesive lambda = 10 points irreversible, {} reversible{}; the most break-ups: {}; "
                        "max Qc/Q0 at lambda = 10 significantly below lambda = 1 for {} of {} eps_bar (above for {})",
                        irreversible, n, reversible,
                        unaggregated > 0 ? fmt::format(" ({} more without an aggregate, not judged)", unaggregated) : "", worst, lower,
                        pairs, higher),
            threshold_criterion(c) + "; reproduced if every adhesive lambda = 10 point is irreversible and max Qc/Q0 is significantly lower at lambda = 10 for most eps_bar; "
                                    "not reproduced if a point is reversible or max Qc/Q0 is significantly higher at lambda = 10 for some eps_bar",
            Outcome::not_resolved, {}, {}, {}};
  for (const auto& [a, seeds] : open) ask(v, *a, seeds);
  // Adhesive points still to come, or lambda = 10 groups left out of its fit: "every point" and
  // "most eps_bar" are not shown yet; a reversible point or a higher flux refutes regardless.
  std::vector<const results::Average*> to_come = points_to_come(j.runs.lambda10_runs, j.runs.lambda10_pending);
  std::erase_if(to_come, [](const results::Average* p) { return adhesion(*p) <= 0; });
  v.measured += to_come_text(to_come) + left_out_text(left_out(j.runs.lambda10_fit, [](const results::GroupCase&) { return true; }), "phi");
  const bool waits = !to_come.empty() || !j.runs.lambda10_fit.incomplete.empty();
  if (shortest < c.min_steady_strain) {
    v.outcome = Outcome::no_verdict;
    v.would_change = fmt::format("runs with at least {} steady strain units (the shortest has {:.3g})", c.min_steady_strain, shortest);
  } else if (n > 0 && irreversible == n && 2 * lower > pairs && !waits) v.outcome = Outcome::reproduced;
  else if (reversible > 0 || higher > 0) v.outcome = Outcome::not_reproduced;
  else if (waits) v.would_change = "the lambda = 10 runs still to come";
  else
    v.would_change = fmt::format("{} points neither side of the threshold's range ({} above its central value: the verdict flips within the constant's plausible range); "
                                 "longer runs or more seeds narrow their intervals{}",
                                 n - irreversible - reversible, leaning, nearest_text(open));
  return v;
}

Verdict reversible_aggregation(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("At lambda = 1 aggregation is reversible for physiological eps_bar ({}) and irreversible for large eps_bar; "
                                    "the seed's cases (Ca = {}, phi = {}): {} and {} reversible, {} and {} irreversible",
                                    c.physiological_adhesion, c.seed_reversibility_capillary, c.seed_reversibility_hematocrit,
                                    c.seed_reversible[0], c.seed_reversible[1], c.seed_irreversible[0], c.seed_irreversible[1]);
  struct Case {
    double phi, eps;
    bool reversible;
    const std::vector<results::Average>* runs;
  };
  std::vector<Case> cases;
  // The dense point: the physiological eps_bar against the largest of the dense runs.
  double largest = 0;
  for (const results::Average& a : j.runs.dense_runs)
    if (counted(a) && contrast(a) == 1.0) largest = std::max(largest, adhesion(a));
  if (largest > c.physiological_adhesion) {
    cases.push_back({c.dense_hematocrit, c.physiological_adhesion, true, &j.runs.dense_runs});
    cases.push_back({c.dense_hematocrit, largest, false, &j.runs.dense_runs});
  }
  for (const double eps : c.seed_reversible) cases.push_back({c.seed_reversibility_hematocrit, eps, true, &j.runs.flux_runs});
  for (const double eps : c.seed_irreversible) cases.push_back({c.seed_reversibility_hematocrit, eps, false, &j.runs.flux_runs});
  const double ca = c.seed_reversibility_capillary;
  int agree = 0, contradict = 0, judged = 0, reversible_present = 0, irreversible_present = 0, leaning = 0;
  double shortest = INFINITY;
  std::string measured;
  std::vector<std::pair<const results::Average*, int>> open;  // with the seeds that would decide them
  for (const Case& k : cases) {
    const Runs runs = select(*k.runs, ca, 1.0, k.phi, k.eps);
    if (runs.empty()) continue;
    ++judged;
    const BreakUps b = breakups_of(runs);
    shortest = std::min(shortest, b.shortest);
    const Threshold t = threshold_for(c, select(*k.runs, ca, 1.0, k.phi, 0.0));
    const Judgement r = judge(b, t);
    if (r.kind == Kind::open) open.emplace_back(runs.front(), seeds_to_decide(b, t));
    const Kind expected = k.reversible ? Kind::reversible : Kind::irreversible;
    agree += r.kind == expected;
    contradict += r.kind != expected && r.kind != Kind::open;
    leaning += (k.reversible && r.leans_reversible) || (!k.reversible && r.leans_irreversible);
    (k.reversible ? reversible_present : irreversible_present) += 1;
    measured += fmt::format("{}phi {}, eps_bar {} (the seed: {}): {}", measured.empty() ? "" : "; ", k.phi, k.eps,
                            k.reversible ? "reversible" : "irreversible", r.text);
  }
  if (judged == 0 || reversible_present == 0 || irreversible_present == 0)
    return missing(10, s, fmt::format("lambda = 1 runs at Ca = {} with a physiological and a large eps_bar", ca));
  Verdict v{10, s, measured,
            threshold_criterion(c) + fmt::format("; judged at the seed's cases and at phi = {} (the physiological eps_bar and the largest run); "
                                                "reproduced if every case present is what the seed says; not reproduced if one is significantly the other",
                                                c.dense_hematocrit),
            Outcome::not_resolved, {}, {}, {}};
  for (const auto& [a, seeds] : open) ask(v, *a, seeds);
  // A case still to come (no run finished: the seed's cases, or a dense energy above the largest
  // judged): "every case" is not shown yet; a contradicted case refutes regardless.
  std::vector<const results::Average*> to_come = points_to_come(j.runs.dense_runs, j.runs.dense_pending);
  std::erase_if(to_come, [&](const results::Average* p) {
    return contrast(*p) != 1.0 || capillary(*p) != ca || std::abs(phi_of(*p) - c.dense_hematocrit) >= 0.005 ||
           (adhesion(*p) <= largest && adhesion(*p) != c.physiological_adhesion);
  });
  for (const results::Average* p : points_to_come(j.runs.flux_runs, j.runs.flux_pending)) {
    const bool seed_case = std::find(c.seed_reversible.begin(), c.seed_reversible.end(), adhesion(*p)) != c.seed_reversible.end() ||
                           std::find(c.seed_irreversible.begin(), c.seed_irreversible.end(), adhesion(*p)) != c.seed_irreversible.end();
    if (seed_case && contrast(*p) == 1.0 && capillary(*p) == ca && std::abs(phi_of(*p) - c.seed_reversibility_hematocrit) < 0.005)
      to_come.push_back(p);
  }
  v.measured += to_come_text(to_come);
  if (shortest < c.min_steady_strain) {
    v.outcome = Outcome::no_verdict;
    v.would_change = fmt::format("runs with at least {} steady strain units (the shortest has {:.3g})", c.min_steady_strain, shortest);
  } else if (contradict > 0) v.outcome = Outcome::not_reproduced;
  else if (agree == judged && to_come.empty()) v.outcome = Outcome::reproduced;
  else if (!to_come.empty()) v.would_change = fmt::format("the {} cases still to come", to_come.size());
  else
    v.would_change = fmt::format("{} of {} cases open ({} on the seed's side of the central threshold: the verdict flips within the constant's plausible range); "
                                 "longer runs or more seeds narrow their intervals{}",
                                 judged - agree, judged, leaning, nearest_text(open));
  return v;
}

}  // namespace rbc::claims
