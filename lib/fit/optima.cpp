#include "fit/optima.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "fit/data_extreme.hpp"
#include "fit/extremum.hpp"
#include "fit/polynomial_fit.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/pool.hpp"

namespace rbc::fit {
namespace {

using results::FitGroup;
using results::FitPoint;
using results::GroupCase;
using results::OptimumFit;
using results::OptimumKind;

// A pooled average's point: its seeds, their spread and the dof its error rests on go into the fit's data.
FitPoint pooled_point(double x, const results::Average& average, const results::Estimate& estimate) {
  return {x, estimate.mean, estimate.stderr_, average.seeds, estimate.replica_sd, results::error_dof(average)};
}

// Effective degrees of freedom of a fitted optimum's position (Welch-Satterthwaite): its variance
// is sum_i (c_i s_i)^2 to first order, c_i the change of the position per unit change of point
// i's y (found by redoing the fit with y_i moved by a small fraction of s_i), and each share
// carries its point's dof: nu = (sum v_i)^2 / sum v_i^2 / nu_i. Where the fit is worse than the
// errors allow, its covariance is scaled by chi^2/dof (fit/polynomial_fit.hpp), an estimate with
// only the residual degrees of freedom, which then cap nu. A point whose move pushes the optimum
// off the interior leaves the least sure point's dof. The value at the optimum keeps the least
// sure point's dof: the count overstates it there (its intervals covered 90 % of a nominal 95 %,
// fit_test's coverage test), as Satterthwaite does when one or two points of few seeds dominate.
double least_dof(const std::vector<FitPoint>& points) {
  double least = std::numeric_limits<double>::infinity();
  for (const FitPoint& p : points) least = std::min(least, p.dof);
  return least;
}
double optimum_dof(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& s,
                   const std::vector<FitPoint>& points, const std::vector<int>& powers, int kind,
                   const PolynomialFit& fit, const Extremum& e) {
  double v = 0, w = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double h = 1e-3 * s[i];
    std::vector<double> moved = y;
    moved[i] += h;
    Extremum m;
    try {
      m = find_extremum(fit_polynomial(x, moved, s, powers), x.front(), x.back(), kind);
    } catch (const std::runtime_error&) {  // its optimum at the edge of the range
      return least_dof(points);
    }
    if (m.shape != "interior") return least_dof(points);
    const double share = std::pow((m.x - e.x) / h * s[i], 2);
    v += share;
    if (std::isfinite(points[i].dof)) w += share * share / points[i].dof;
  }
  const double nu = w > 0 ? v * v / w : std::numeric_limits<double>::infinity();
  return fit.chi2 > fit.dof ? std::min(nu, static_cast<double>(fit.dof)) : nu;
}

// The estimate a fit needs of an average (refused where it was not measured).
const results::Estimate& measured(const std::optional<results::Estimate>& e, const char* name, std::size_t input) {
  if (!e) throw std::invalid_argument(fmt::format("input {}: no \"{}\"", input, name));
  return *e;
}

// Groups by their key as the files write it, in the order of that text (as before the types).
using Groups = std::map<std::string, std::pair<GroupCase, std::vector<FitPoint>>>;

void add(Groups& groups, const GroupCase& key, FitPoint point) {
  auto& [k, points] = groups[results::to_json(key).dump()];
  k = key;
  points.push_back(std::move(point));
}

// Fits one group: x is the fitted variable, or its logarithm where `log_x` (the data keep x).
FitGroup fit_group(const GroupCase& key, std::vector<FitPoint> points, const std::vector<int>& powers, int kind,
                   bool log_x) {
  std::sort(points.begin(), points.end(), [](const FitPoint& a, const FitPoint& b) { return a.x < b.x; });
  FitGroup g;
  g.key = key;
  g.data = points;
  std::vector<FitPoint> on_axis = points;  // the data on the fitted axis, x or ln x
  if (log_x)
    for (FitPoint& p : on_axis) p.x = std::log(p.x);
  if (const auto d = data_extreme(on_axis, kind)) {
    g.data_star = log_x ? results::Estimate{std::exp(d->at.mean), std::exp(d->at.mean) * d->at.stderr_, std::nullopt} : d->at;
    g.data_extreme = d->value;
    g.data_star_dof = d->at_dof;
    g.data_extreme_dof = d->value_dof;
  }
  if (points.size() <= powers.size()) {
    g.shape = "too few points";
    return g;
  }
  std::vector<double> x, y, s;
  for (const FitPoint& p : points) {
    x.push_back(log_x ? std::log(p.x) : p.x);
    y.push_back(p.y);
    s.push_back(p.stderr_);
  }
  const PolynomialFit f = fit_polynomial(x, y, s, powers);
  const Extremum e = find_extremum(f, x.front(), x.back(), kind);
  g.coefficients = f.coefficients;
  g.chi2_per_dof = f.chi2 / f.dof;
  g.shape = e.shape;
  if (e.shape == "interior") {
    g.star = log_x ? results::Estimate{std::exp(e.x), std::exp(e.x) * e.x_err, std::nullopt}
                   : results::Estimate{e.x, e.x_err, std::nullopt};
    g.extreme = results::Estimate{e.y, e.y_err, std::nullopt};
    g.star_dof = optimum_dof(x, y, s, points, powers, kind, f, e);
    g.extreme_dof = least_dof(points);
  }
  return g;
}

// What runs still to finish will add to each group (by its key's text): values of the fitted
// variable no finished run of the group has, which cut its curve, and values where one seed has
// finished and more are to come: one run's error is its block error, no estimate of the seeds'
// spread (several times larger, docs/accuracy.md), so such a point is not yet a point of a
// replicated study. Either way the group is left out. A point of two finished seeds or more
// stands while its further seeds run.
struct Wait {
  GroupCase key;
  std::set<double> missing, one_seed;
};
using Waiting = std::map<std::string, Wait>;

void wait_for(Waiting& waiting, const Groups& groups, const GroupCase& key, double x) {
  const std::string name = results::to_json(key).dump();
  bool one_seed = false;
  if (const auto g = groups.find(name); g != groups.end())
    for (const FitPoint& p : g->second.second)
      if (std::abs(p.x - x) <= 1e-9 * std::abs(x)) {
        if (p.seeds.size() >= 2) return;  // finished at x, its further seeds still running
        one_seed = true;
      }
  Wait& w = waiting[name];
  w.key = key;
  (one_seed ? w.one_seed : w.missing).insert(x);
}

// Moves the waiting groups out of `groups` into the fit's incomplete list.
void leave_out_waiting(Groups& groups, const Waiting& waiting, const char* variable, int digits, OptimumFit& out) {
  const auto list = [&](const std::set<double>& xs) {
    std::string at;
    for (const double x : xs) at += fmt::format("{}{:.{}g}", at.empty() ? "" : ", ", x, digits);
    return at;
  };
  for (const auto& [name, w] : waiting) {
    const bool started = groups.erase(name) > 0;
    std::string why = w.missing.empty() ? "" : fmt::format("pending at {} {}", variable, list(w.missing));
    if (!w.one_seed.empty()) why += fmt::format("{}one seed so far at {} {}", why.empty() ? "" : "; ", variable, list(w.one_seed));
    out.incomplete.push_back({w.key, started ? why : "no run finished"});
  }
}

}  // namespace

OptimumFit optimal_hematocrit(const std::vector<results::Average>& runs, const std::vector<results::Average>& pending) {
  const std::vector<results::Average> averages = results::pool_replicas(runs);
  Groups groups;
  for (std::size_t i = 0; i < averages.size(); ++i) {
    const results::Average& a = averages[i];
    if (a.hematocrit <= 0) continue;  // the cell-free channel: Qc = 0 by definition, not a data point
    add(groups, {a.case_, false, std::nullopt}, pooled_point(a.hematocrit, a, measured(a.flux_ratio, "flux_ratio", i + 1)));
  }
  OptimumFit out{OptimumKind::optimal_hematocrit,
                 "Qc/Q0 = phi (a0 + a1 phi [+ a2 phi^2 with 5 points or more]), weighted by the flux errors",
                 {}, {}, {}, {}};
  // The phi range the fit covers, the runs to come included.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [name, group] : groups)
    for (const FitPoint& p : group.second) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
  Waiting waiting;
  for (const results::Average& p : pending) {
    if (p.hematocrit <= 0) continue;
    results::Case c = p.case_;
    c.seed = 0;  // as pooled
    wait_for(waiting, groups, {c, false, std::nullopt}, p.hematocrit);
    lo = std::min(lo, p.hematocrit), hi = std::max(hi, p.hematocrit);
  }
  leave_out_waiting(groups, waiting, "phi", 3, out);  // the achieved phi, as the data show it
  // A group whose data stop short of either end of the range (a run stopped on a guard) too.
  const double slack = 1e-6 * hi;
  for (auto& [name, group] : groups) {
    const auto [first, last] = std::minmax_element(group.second.begin(), group.second.end(),
                                                   [](const FitPoint& a, const FitPoint& b) { return a.x < b.x; });
    if (first->x > lo + slack || last->x < hi - slack) {
      out.incomplete.push_back({group.first, fmt::format("phi {:.3g}-{:.3g} of {:.3g}-{:.3g}", first->x, last->x, lo, hi)});
      continue;
    }
    const std::vector<int> powers = group.second.size() >= 5 ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 2};
    out.groups.push_back(fit_group(group.first, group.second, powers, +1, false));
  }
  return out;
}

OptimumFit optimal_adhesion(const OptimumFit& hematocrit_fit) {
  if (hematocrit_fit.kind != OptimumKind::optimal_hematocrit)
    throw std::invalid_argument("optimal adhesion needs an optimal_hematocrit fit");
  const auto spanning = [](GroupCase key) {
    key.spans_adhesion = true;
    key.case_.adhesion_energy = key.case_.reynolds = 0;
    return key;
  };
  Groups groups;
  for (const FitGroup& g : hematocrit_fit.groups) {
    const double eps = g.key.case_.adhesion_energy;
    if (eps <= 0 || !g.data_extreme) continue;
    add(groups, spanning(g.key), {eps, g.data_extreme->mean, g.data_extreme->stderr_, {}, std::nullopt, g.data_extreme_dof});
  }
  OptimumFit out{OptimumKind::optimal_adhesion,
                 "max Qc/Q0 = b0 + b1 x + b2 x^2, x = ln eps_bar (eps_bar > 0; max Qc/Q0 where the data peak in phi, groups whose highest point is inside the phi range)",
                 {}, {}, {}, {}};
  // A (Ca, lambda) whose hematocrit fit left an adhesive group out misses that eps_bar's maximum.
  std::map<std::string, std::pair<GroupCase, std::string>> cut;
  for (const results::IncompleteGroup& g : hematocrit_fit.incomplete) {
    const double eps = g.key.case_.adhesion_energy;
    if (eps <= 0) continue;
    auto& [key, why] = cut[results::to_json(spanning(g.key)).dump()];
    key = spanning(g.key);
    why += fmt::format("{}eps_bar {:g} left out of the hematocrit fit ({})", why.empty() ? "" : "; ", eps, g.why);
  }
  for (const auto& [name, c] : cut) {
    groups.erase(name);
    out.incomplete.push_back({c.first, c.second});
  }
  for (auto& [name, group] : groups) out.groups.push_back(fit_group(group.first, group.second, {0, 1, 2}, +1, true));
  return out;
}

OptimumFit minimal_viscosity(const std::vector<results::Average>& runs, const std::vector<results::Average>& pending) {
  const std::vector<results::Average> averages = results::pool_replicas(runs);
  const auto key_of = [](const results::Average& a) {
    GroupCase key{a.case_, true, std::round(a.hematocrit * 1e3) / 1e3};
    key.case_.adhesion_energy = key.case_.reynolds = 0;
    key.case_.seed = 0;
    return key;
  };
  Groups groups;
  for (std::size_t i = 0; i < averages.size(); ++i) {
    const results::Average& a = averages[i];
    const double eps = a.case_.adhesion_energy;
    if (eps <= 0) continue;
    add(groups, key_of(a), pooled_point(eps, a, measured(a.normalized_viscosity, "normalized_viscosity", i + 1)));
  }
  OptimumFit out{OptimumKind::minimal_viscosity,
                 "[eta] = c0 + c1 x + c2 x^2, x = ln eps_bar (eps_bar > 0); weighted by the errors", {}, {}, {}, {}};
  Waiting waiting;
  for (const results::Average& p : pending)
    if (p.case_.adhesion_energy > 0 && p.hematocrit > 0) wait_for(waiting, groups, key_of(p), p.case_.adhesion_energy);
  leave_out_waiting(groups, waiting, "eps_bar", 6, out);
  for (auto& [name, group] : groups) out.groups.push_back(fit_group(group.first, group.second, {0, 1, 2}, -1, true));
  return out;
}

}  // namespace rbc::fit
