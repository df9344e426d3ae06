#include "claims/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/replicas.hpp"

namespace rbc::claims {
namespace {

using nlohmann::json;

constexpr const char* reproduced = "reproduced";
constexpr const char* not_reproduced = "not reproduced";
constexpr const char* not_resolved = "not resolved";

struct Value {
  double mean = NAN, err = NAN;
  bool ok() const { return std::isfinite(mean) && std::isfinite(err); }
};

Value value(const json& j) {
  if (!j.is_object() || !j.contains("mean")) return {};
  return {j["mean"].get<double>(), j["stderr"].get<double>()};
}

// > 0: a significantly above b; < 0: significantly below; 0: not resolved.
int compare(Value a, Value b) {
  const double d = a.mean - b.mean, s = 2 * std::hypot(a.err, b.err);
  return d > s ? 1 : d < -s ? -1 : 0;
}

std::string show(Value v) { return v.ok() ? fmt::format("{:.3g} ± {:.2g}", v.mean, v.err) : "n/a"; }

const json* groups(const json& fit) {
  return fit.is_object() && fit.contains("groups") ? &fit["groups"] : nullptr;
}

// Groups of a fit by (Ca, eps_bar).
std::map<double, std::map<double, const json*>> by_ca_eps(const json& fit) {
  std::map<double, std::map<double, const json*>> m;
  if (const json* g = groups(fit))
    for (const json& x : *g)
      m[x["case"]["capillary"].get<double>()][x["case"]["adhesion_energy"].get<double>()] = &x;
  return m;
}

// Steady strain units a run averaged over: break-up rates from shorter runs see too few events.
double span(const json& avg) { return avg["strain"].get<double>() - avg["steady_from"].get<double>(); }
constexpr double min_span = 20.0;

// An optimum that the data show, not only the fitted curve: the group's fit has an interior
// extreme and some point of its data lies significantly beyond both end points (above them
// for a maximum, kind = +1; below them for a minimum, kind = -1). A quadratic in ln eps_bar
// puts its vertex inside the range whenever it curves the right way, even over data that only
// rise: at Ca = 0.9 and phi = 0.46 [eta] goes 2.66, 2.87, ..., 4.69 over eps_bar = 5.2 ... 220.91
// (make adhesion-range, quick) and the vertex falls at 8.5, next to the first point.
bool shown_by_data(const json& group, const std::string& value, int kind) {
  if (group["shape"] != "interior" || !group.contains("data")) return false;
  const json& d = group["data"];
  const auto at = [&](const json& p) { return Value{p[value].get<double>(), p["stderr"].get<double>()}; };
  for (std::size_t i = 1; i + 1 < d.size(); ++i)
    if (kind * compare(at(d[i]), at(d.front())) > 0 && kind * compare(at(d[i]), at(d.back())) > 0) return true;
  return false;
}

std::string shape_of(const json& group, bool shown) {
  const std::string shape = group["shape"].get<std::string>();
  return shape == "interior" && !shown ? "interior fit, not shown by the data" : shape;
}

Verdict missing(int claim, const std::string& statement, const std::string& what) {
  return {claim, statement, "no data: " + what, "", not_resolved};
}

Verdict claim1(const Evidence& e) {
  const std::string s = "Qc/Q0(phi) has an interior maximum (an optimal hematocrit) for every Ca and eps_bar";
  const json* g = groups(e.flux_fit);
  if (!g || g->empty()) return missing(1, s, "no optimal-hematocrit fit");
  int interior = 0, monotonic = 0, total = 0;
  for (const json& x : *g) {
    ++total;
    interior += x["shape"] == "interior";
    monotonic += x["shape"] == "rising" || x["shape"] == "falling";
  }
  return {1, s, fmt::format("{} of {} (Ca, eps_bar) groups with an interior phi*, {} monotonic", interior, total, monotonic),
          "reproduced if every group's fitted curve peaks inside the phi range; not reproduced if a quarter of them or more are monotonic",
          interior == total ? reproduced : 4 * monotonic >= total ? not_reproduced : not_resolved};
}

Verdict claim2(const Evidence& e) {
  const std::string s = "At Ca = 0.9 the optimal hematocrit moves to higher phi as eps_bar grows";
  const auto m = by_ca_eps(e.flux_fit);
  const auto it = m.find(0.9);
  if (it == m.end() || it->second.size() < 2) return missing(2, s, "Ca = 0.9 groups");
  const Value lo = value((*it->second.begin()->second)["phi_star"]);
  const Value hi = value((*it->second.rbegin()->second)["phi_star"]);
  const int c = lo.ok() && hi.ok() ? compare(hi, lo) : 0;
  return {2, s, fmt::format("phi* = {} at eps_bar = {}, {} at eps_bar = {}", show(lo), it->second.begin()->first,
                            show(hi), it->second.rbegin()->first),
          "phi* at the largest eps_bar against eps_bar = 0: significantly higher / lower",
          c > 0 ? reproduced : c < 0 ? not_reproduced : not_resolved};
}

Verdict claim3(const Evidence& e) {
  const std::string s = "max Qc/Q0 rises, peaks at an optimal eps_bar*, then falls; eps_bar* grows with Ca";
  const json* g = groups(e.adhesion_fit);
  if (!g || g->empty()) return missing(3, s, "no optimal-adhesion fit");
  std::vector<std::pair<double, Value>> stars;
  int interior = 0, vertices = 0;  // optima the data show; fits with any interior vertex
  std::string measured;
  for (const json& x : *g) {
    const double ca = x["case"]["capillary"].get<double>();
    const Value v = value(x["adhesion_energy_star"]);
    const bool shown = shown_by_data(x, "max_flux_ratio", +1);
    interior += shown;
    vertices += x["shape"] == "interior";
    if (shown && v.ok()) stars.emplace_back(ca, v);
    measured += fmt::format("{}Ca {}: {} ({})", measured.empty() ? "" : "; ", ca, show(v), shape_of(x, shown));
  }
  std::sort(stars.begin(), stars.end(), [](auto& a, auto& b) { return a.first < b.first; });
  bool grows = stars.size() >= 2, falls = false;
  for (std::size_t k = 1; k < stars.size(); ++k) {
    const int c = compare(stars[k].second, stars[k - 1].second);
    grows = grows && c >= 0;
    falls = falls || c < 0;
  }
  const bool rising = grows && stars.size() >= 2 && compare(stars.back().second, stars.front().second) > 0;
  const bool all = interior == static_cast<int>(g->size());
  return {3, s, "eps_bar*: " + measured,
          "reproduced if every Ca has an interior eps_bar* that its data show (a point significantly above both ends of the eps_bar range) and eps_bar* rises significantly from the lowest to the highest Ca without a significant fall; not reproduced if no Ca's fit has an interior maximum, or eps_bar* falls significantly from one Ca to the next",
          all && rising ? reproduced : (vertices == 0 || falls) && g->size() >= 2 ? not_reproduced : not_resolved};
}

Verdict claim4(const Evidence& e) {
  const std::string s = "Without adhesion the smallest max Qc/Q0 is ~0.3; adhesion lifts it to ~0.4 (Ca = 25, eps_bar ~ 200), +30 %";
  const auto m = by_ca_eps(e.flux_fit);
  Value smallest;
  for (const auto& [ca, by_eps] : m)
    if (by_eps.count(0.0)) {
      const Value v = value((*by_eps.at(0.0))["flux_ratio_extreme"]);
      if (v.ok() && !(v.mean >= smallest.mean)) smallest = v;
    }
  const auto ca25 = m.find(25.0);
  if (!smallest.ok() || ca25 == m.end() || !ca25->second.count(0.0)) return missing(4, s, "Ca = 25 groups with phi*");
  const Value none = value((*ca25->second.at(0.0))["flux_ratio_extreme"]);
  const json* best = nullptr;
  for (const auto& [eps, g] : ca25->second)
    if (eps > 0 && (!best || std::abs(eps - 200) < std::abs((*best)["case"]["adhesion_energy"].get<double>() - 200))) best = g;
  const Value with = best ? value((*best)["flux_ratio_extreme"]) : Value{};
  if (!none.ok() || !with.ok()) return missing(4, s, "interior optima at Ca = 25");
  const double gain = with.mean / none.mean - 1;
  const double gain_err = (1 + gain) * std::hypot(with.err / with.mean, none.err / none.mean);
  const int c = compare(with, none);
  return {4, s, fmt::format("smallest max Qc/Q0 without adhesion {}; at Ca = 25: {} (eps_bar = 0), {} (eps_bar = {}): gain {:+.0f} ± {:.0f} %",
                            show(smallest), show(none), show(with), (*best)["case"]["adhesion_energy"].get<double>(),
                            100 * gain, 100 * gain_err),
          "reproduced if the gain at Ca = 25 is significantly positive and within max(10 %, 2 errors) of +30 %; not reproduced if it is significantly not positive",
          c > 0 && std::abs(gain - 0.3) < std::max(0.1, 2 * gain_err) ? reproduced : c <= 0 && gain + 2 * gain_err < 0.1 ? not_reproduced : not_resolved};
}

Verdict claim5(const Evidence& e) {
  const std::string s = "Over a wide phi range adhesion first lowers [eta], then raises it; the gap reaches ~50 %";
  // Per (Ca, phi): [eta] at eps_bar = 0, the smallest [eta] at eps_bar > 0, [eta] at the largest eps_bar.
  std::map<std::pair<double, double>, std::map<double, Value>> eta;
  for (const json& a : e.flux_runs)
    eta[{a["case"]["capillary"].get<double>(), std::round(a["hematocrit"].get<double>() * 100) / 100}]
       [a["case"]["adhesion_energy"].get<double>()] = value(a["normalized_viscosity"]);
  if (eta.empty()) return missing(5, s, "flux-hematocrit averages");
  int pattern = 0, opposite = 0;
  double gap = 0;
  for (const auto& [key, by_eps] : eta) {
    if (!by_eps.count(0.0) || by_eps.size() < 3) continue;
    const Value zero = by_eps.at(0.0), last = by_eps.rbegin()->second;
    Value low = last;
    for (const auto& [eps, v] : by_eps)
      if (eps > 0 && v.mean < low.mean) low = v;
    if (compare(low, zero) < 0 && compare(last, low) > 0) ++pattern;
    if (compare(low, zero) >= 0 && compare(by_eps.begin()->second, zero) == 0 && compare(last, zero) < 0) ++opposite;
    gap = std::max(gap, (last.mean - low.mean) / std::abs(low.mean));
  }
  return {5, s, fmt::format("{} of {} (Ca, phi) points lowered then raised (significantly); largest rise from the minimum {:.0f} %", pattern, eta.size(), 100 * gap),
          "reproduced if at least half of the (Ca, phi) points show a significant dip below eps_bar = 0 and a significant rise after it",
          2 * pattern >= static_cast<int>(eta.size()) ? reproduced : pattern == 0 && opposite > 0 ? not_reproduced : not_resolved};
}

Verdict claim6(const Evidence& e) {
  const std::string s = "At phi = 0.46, [eta](eps_bar) has a minimum whose position depends on Ca";
  const json* g = groups(e.viscosity_fit);
  std::vector<std::pair<double, Value>> minima;
  std::string measured;
  int interior = 0, count = 0, resolved_monotonic = 0;
  if (g)
    for (const json& x : *g) {
      if (std::abs(x["case"]["hematocrit"].get<double>() - 0.46) > 0.01) continue;
      ++count;
      const bool shown = shown_by_data(x, "normalized_viscosity", -1);
      interior += shown;
      if ((x["shape"] == "rising" || x["shape"] == "falling") && x["data"].size() >= 2) {
        const json& d = x["data"];
        const Value first{d.front()["normalized_viscosity"].get<double>(), d.front()["stderr"].get<double>()};
        const Value last{d.back()["normalized_viscosity"].get<double>(), d.back()["stderr"].get<double>()};
        resolved_monotonic += compare(first, last) != 0;
      }
      const Value v = value(x["adhesion_energy_star"]);
      if (shown && v.ok()) minima.emplace_back(x["case"]["capillary"].get<double>(), v);
      measured += fmt::format("{}Ca {}: {} ({})", measured.empty() ? "" : "; ", x["case"]["capillary"].get<double>(), show(v), shape_of(x, shown));
    }
  if (count == 0) return missing(6, s, "a minimal-viscosity fit at phi = 0.46");
  bool differs = false;
  for (std::size_t a = 0; a < minima.size(); ++a)
    for (std::size_t b = a + 1; b < minima.size(); ++b) differs = differs || compare(minima[a].second, minima[b].second) != 0;
  return {6, s, "eps_bar of minimal [eta]: " + measured,
          "reproduced if every Ca has an interior minimum that its data show (a point significantly below both ends of the eps_bar range) and two of them differ significantly; not reproduced if every Ca's [eta] is monotonic in eps_bar with its end values significantly apart",
          interior == count && differs ? reproduced : resolved_monotonic == count ? not_reproduced : not_resolved};
}

// eta_eff/eta0 of the Ca sweep: lambda -> eps_bar -> Ca -> value.
std::map<double, std::map<double, std::map<double, Value>>> relative_viscosity_by_lambda(const std::vector<json>& runs) {
  std::map<double, std::map<double, std::map<double, Value>>> m;
  for (const json& r : runs) {
    const Value v = value(r["relative_viscosity"]);
    if (v.ok())
      m[r["case"]["viscosity_contrast"].get<double>()][r["case"]["adhesion_energy"].get<double>()]
       [r["case"]["capillary"].get<double>()] = v;
  }
  return m;
}

// A point of the Ca sweep: (lambda, eps_bar, Ca).
struct SweepPoint {
  double lambda, eps, ca;
};

// eta_eff/eta0 at a minus at b, seed by seed, from the runs before pooling: one difference per
// seed that has both points. Seed k starts every point of the sweep from the same arrangement
// (the placement depends on the seed and the channel alone:
// Placement.DeterministicFromTheSeedAloneAndOrientationsAreRandom), and the seeds' spread at one
// point carries over to the next (at R0 = 15 the same seed is the most viscous at every Ca), so
// the seeds' own differences say more than the pooled ends. Reported beside the verdict, which
// compares the pooled values as independent: the cautious reading, and the criterion fixed
// before the runs.
std::vector<double> seed_differences(const std::vector<json>& runs, SweepPoint a, SweepPoint b) {
  std::map<int, std::pair<Value, Value>> pairs;
  for (const json& r : runs) {
    const json& c = r["case"];
    const double lambda = c["viscosity_contrast"].get<double>(), eps = c["adhesion_energy"].get<double>(),
                 ca = c["capillary"].get<double>();
    const bool is_a = lambda == a.lambda && eps == a.eps && ca == a.ca;
    if (!is_a && !(lambda == b.lambda && eps == b.eps && ca == b.ca)) continue;
    auto& [at_a, at_b] = pairs[c.contains("seed") ? c["seed"].get<int>() : 1];
    (is_a ? at_a : at_b) = value(r["relative_viscosity"]);
  }
  std::vector<double> d;
  for (const auto& [seed, v] : pairs)
    if (v.first.ok() && v.second.ok()) d.push_back(v.first.mean - v.second.mean);
  return d;
}

// The mean of the differences with its standard error.
Value mean_difference(const std::vector<double>& d) {
  const double n = static_cast<double>(d.size());
  double mean = 0, var = 0;
  for (const double x : d) mean += x / n;
  for (const double x : d) var += (x - mean) * (x - mean) / (n - 1);
  return {mean, std::sqrt(var / n)};
}

// How the seeds' eta_eff/eta0 falls from Ca = low to high on the (lambda, eps_bar) curve; empty
// below two seeds with both ends.
std::string paired_by_seed(const std::vector<json>& runs, double lambda, double eps, double low, double high) {
  const std::vector<double> falls = seed_differences(runs, {lambda, eps, low}, {lambda, eps, high});
  if (falls.size() < 2) return "";
  return fmt::format(" (paired by seed: {} of {} fall, by {} on average)",
                     std::count_if(falls.begin(), falls.end(), [](double d) { return d > 0; }), falls.size(),
                     show(mean_difference(falls)));
}

// How far the curve of eps_bar lies above the one without adhesion at Ca, seed by seed (the
// merging half of the claim); empty below two seeds with both.
std::string apart_by_seed(const std::vector<json>& runs, double lambda, double eps, double ca) {
  const std::vector<double> d = seed_differences(runs, {lambda, eps, ca}, {lambda, 0.0, ca});
  if (d.size() < 2) return "";
  return fmt::format(" (at Ca = {}, minus eps_bar 0 paired by seed: {} over {} seeds)", ca, show(mean_difference(d)), d.size());
}

Verdict claim7(const Evidence& e, const std::vector<json>& unpooled_runs) {
  const std::string s = "Shear thinning: eta_eff falls with Ca; at lambda = 1 the curves for different eps_bar merge at high Ca, at lambda = 10 they do not";
  const auto m = relative_viscosity_by_lambda(e.capillary_runs);
  // Without lambda = 10 (a study of lambda = 1 alone) the thinning and the merging at lambda = 1
  // are still judged: a curve that rises refutes the claim by itself.
  if (!m.count(1.0)) return missing(7, s, "the Ca sweep at phi = 0.4 for lambda = 1");
  int curves = 0, thinning = 0, thickening = 0;
  std::map<double, bool> apart;  // lambda -> some eps_bar pair significantly apart at the largest Ca
  std::string measured;
  for (const auto& [lambda, by_eps] : m) {
    double top = 0;
    for (const auto& [eps, by_ca] : by_eps) top = std::max(top, by_ca.rbegin()->first);
    std::vector<std::pair<double, Value>> at_top;
    std::string values;
    for (const auto& [eps, by_ca] : by_eps) {
      if (by_ca.size() < 2) continue;
      ++curves;
      const int c = compare(by_ca.begin()->second, by_ca.rbegin()->second);
      thinning += c > 0;
      thickening += c < 0;
      if (by_ca.rbegin()->first == top) at_top.emplace_back(eps, by_ca.rbegin()->second);
      values += fmt::format("{}eps_bar {}: {} at Ca = {} to {} at Ca = {}{}{}", values.empty() ? "" : ", ", eps,
                            show(by_ca.begin()->second), by_ca.begin()->first, show(by_ca.rbegin()->second), by_ca.rbegin()->first,
                            paired_by_seed(unpooled_runs, lambda, eps, by_ca.begin()->first, by_ca.rbegin()->first),
                            eps > 0 && by_ca.rbegin()->first == top ? apart_by_seed(unpooled_runs, lambda, eps, top) : "");
    }
    apart[lambda] = false;
    for (std::size_t a = 0; a < at_top.size(); ++a)
      for (std::size_t b = a + 1; b < at_top.size(); ++b)
        apart[lambda] = apart[lambda] || compare(at_top[a].second, at_top[b].second) != 0;
    measured += fmt::format("{}lambda = {}, eta_eff/eta0: {}", measured.empty() ? "" : "; ", lambda, values);
  }
  if (!m.count(10.0)) measured += "; lambda = 10 not run";
  measured = fmt::format("{} of {} (lambda, eps_bar) curves fall significantly from the smallest to the largest Ca, {} rise; ",
                         thinning, curves, thickening) + measured;
  const bool merged1 = !apart[1.0], apart10 = m.count(10.0) && apart[10.0];
  return {7, s, measured,
          "reproduced if every curve falls significantly from the smallest to the largest Ca, no two eps_bar differ significantly at the largest Ca at lambda = 1, and two do at lambda = 10; not reproduced if a curve rises significantly or two eps_bar differ significantly at the largest Ca at lambda = 1",
          thinning == curves && merged1 && apart10 ? reproduced : thickening > 0 || !merged1 ? not_reproduced : not_resolved};
}

// Claim 10 calls aggregation reversible where aggregates break up at least this often a strain
// unit; claim 8's "do not break up" is its complement, significantly below it.
constexpr double reversible_rate = 0.05;

// The break-up rate of the runs of one point (all its seeds): the mean of the runs' rates, with
// the larger of the seeds' spread and the counting error. A run that broke up N times in S
// steady strain units has the rate N/S and, as a Poisson count, the error sqrt(N)/S; no event
// at all counts as the error of one (sqrt(1)/S: none in S strain units does not exclude a
// rate of 1/S). Seeds are pooled as every other estimate (analysis::pool_estimate).
struct BreakUps {
  Value rate;
  double events = 0, strain = 0, shortest = 1e300;
  std::size_t runs = 0;
};

BreakUps breakups_of(const std::vector<const json*>& runs) {
  BreakUps b;
  std::vector<double> rates, errors;
  for (const json* a : runs) {
    const double S = span(*a), r = (*a)["aggregation"]["breakups_per_strain"].get<double>();
    const double N = std::round(r * S);  // the run's rate is its count over S (run/average.cpp)
    rates.push_back(r);
    errors.push_back(std::sqrt(std::max(N, 1.0)) / S);
    b.events += N;
    b.strain += S;
    b.shortest = std::min(b.shortest, S);
  }
  b.runs = runs.size();
  if (runs.size() == 1) b.rate = {rates[0], errors[0]};
  else if (runs.size() > 1) {
    const analysis::Pooled p = analysis::pool_estimate(rates, errors);
    b.rate = {p.mean, p.error};
  }
  return b;
}

// Judged point by point (Ca, eps_bar, phi) on the runs themselves, each point's seeds pooled by
// breakups_of, so that a rate carries its counting error: "do not break up" needs every
// adhesive point significantly below the rate claim 10 calls reversible, and one point
// significantly above it refutes the claim.
Verdict claim8(const Evidence& e, const std::vector<json>& unpooled_lambda10) {
  const std::string s = "At lambda = 10 aggregates do not break up, even at physiological eps_bar, and the cell flux drops sharply";
  const auto l10 = by_ca_eps(e.lambda10_fit), l1 = by_ca_eps(e.flux_fit);
  std::map<std::string, std::vector<const json*>> points;
  for (const json& a : unpooled_lambda10)
    if (a["case"]["adhesion_energy"].get<double>() > 0 && a["aggregation"]["breakups_per_strain"].is_number())
      points[analysis::point_key(a)].push_back(&a);
  if (!l10.count(25.0) || !l1.count(25.0) || points.empty()) return missing(8, s, "lambda = 10 runs and fits at Ca = 25");
  int below = 0, above = 0;
  double shortest = 1e300;
  BreakUps most;
  json most_at;  // the case and hematocrit of the point that breaks up most
  for (const auto& [key, runs] : points) {
    const BreakUps b = breakups_of(runs);
    shortest = std::min(shortest, b.shortest);
    below += b.rate.mean + 2 * b.rate.err < reversible_rate;
    above += b.rate.mean - 2 * b.rate.err > reversible_rate;
    if (most_at.is_null() || b.rate.mean > most.rate.mean) {
      most = b;
      const json& first = *runs.front();
      most_at = {{"capillary", first["case"]["capillary"]}, {"adhesion_energy", first["case"]["adhesion_energy"]},
                 {"hematocrit", first.contains("hematocrit") ? first["hematocrit"] : json(NAN)}};
    }
  }
  int lower = 0, higher = 0, pairs = 0;
  for (const auto& [eps, g] : l10.at(25.0)) {
    if (!l1.at(25.0).count(eps)) continue;
    const Value a = value((*g)["flux_ratio_extreme"]), b = value((*l1.at(25.0).at(eps))["flux_ratio_extreme"]);
    if (!a.ok() || !b.ok()) continue;
    ++pairs;
    lower += compare(a, b) < 0;
    higher += compare(a, b) > 0;
  }
  const auto n = static_cast<int>(points.size());
  const bool long_enough = shortest >= min_span;
  return {8, s, fmt::format("{} of {} adhesive lambda = 10 points break up significantly less than {} times per strain unit, {} significantly more; "
                            "the most: {} ({} break-ups in {:.3g} strain units, {} runs) at Ca = {}, eps_bar = {}, phi = {:.2f} (shortest steady part {:.3g} strain units); "
                            "max Qc/Q0 at lambda = 10 significantly below lambda = 1 for {} of {} eps_bar (above for {})",
                            below, n, reversible_rate, above, show(most.rate), most.events, most.strain, most.runs,
                            most_at["capillary"].get<double>(), most_at["adhesion_energy"].get<double>(),
                            most_at["hematocrit"].get<double>(), shortest, lower, pairs, higher),
          fmt::format("each run over at least {} steady strain units; each point's rate with the larger of its seeds' spread and the counting error (none counts as one): "
                      "reproduced if every adhesive lambda = 10 point breaks up significantly less than {} times per strain unit (claim 10's reversible rate) "
                      "and max Qc/Q0 is significantly lower at lambda = 10 for most eps_bar; not reproduced if a point breaks up significantly more "
                      "or max Qc/Q0 is significantly higher at lambda = 10 for some eps_bar",
                      min_span, reversible_rate),
          !long_enough ? not_resolved
          : below == n && 2 * lower > pairs ? reproduced
          : above > 0 || higher > 0 ? not_reproduced : not_resolved};
}

int peaks(const json& profile) {
  const auto& phi = profile["phi"];
  const std::size_t n = phi.size();
  double mean = 0;
  for (const auto& v : phi) mean += v.get<double>() / static_cast<double>(n);
  // Local maxima above the mean, after a 5-row running mean (lattice-row noise).
  std::vector<double> s(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    int k = 0;
    for (std::size_t i = j >= 2 ? j - 2 : 0; i < std::min(n, j + 3); ++i, ++k) s[j] += phi[i].get<double>();
    s[j] /= k;
  }
  int count = 0;
  for (std::size_t j = 1; j + 1 < n; ++j) count += s[j] > s[j - 1] && s[j] >= s[j + 1] && s[j] > mean;
  return count;
}

double central_fraction(const json& profile) {
  const auto& y = profile["y"];
  const auto& phi = profile["phi"];
  double centre = 0, all = 0;
  for (std::size_t j = 0; j < y.size(); ++j) {
    all += phi[j].get<double>();
    if (std::abs(y[j].get<double>() - 0.5) < 0.25) centre += phi[j].get<double>();
  }
  return all > 0 ? centre / all : NAN;
}

Verdict claim9(const Evidence& e) {
  const std::string s = "At Ca = 25, phi = 0.46, eps_bar = 0 the concentration profile has three peaks; at large eps_bar the peaks go and cells gather at the centre";
  const json *none = nullptr, *strong = nullptr;
  for (const json& a : e.dense_runs) {
    const double eps = a["case"]["adhesion_energy"].get<double>();
    if (eps == 0) none = &a;
    if (!strong || eps > (*strong)["case"]["adhesion_energy"].get<double>()) strong = &a;
  }
  if (!none || !strong || none == strong) return missing(9, s, "concentration-dense averages");
  const int p0 = peaks((*none)["concentration_profile"]), p1 = peaks((*strong)["concentration_profile"]);
  const double c0 = central_fraction((*none)["concentration_profile"]), c1 = central_fraction((*strong)["concentration_profile"]);
  return {9, s, fmt::format("peaks: {} at eps_bar = 0, {} at eps_bar = {}; fraction of cells in the central half {:.2f} -> {:.2f}",
                            p0, p1, (*strong)["case"]["adhesion_energy"].get<double>(), c0, c1),
          "reproduced if eps_bar = 0 shows 3 peaks (local maxima above the mean of the 5-row smoothed profile), the largest eps_bar fewer, and the central half holds more cells",
          p0 == 3 && p1 < p0 && c1 > c0 ? reproduced : p0 != 3 ? not_resolved : not_reproduced};
}

// Judged on the runs themselves, not their pooled means: a pooled point's rate would lose the
// count it came from, and with it the counting error.
Verdict claim10(const std::vector<json>& unpooled_runs) {
  const std::string s = "At lambda = 1 aggregation is reversible for physiological eps_bar and irreversible for large eps_bar";
  std::vector<const json*> physiological, large;
  double largest_eps = 0;
  for (const json& a : unpooled_runs) {
    if (!a["aggregation"]["breakups_per_strain"].is_number()) continue;
    const double eps = a["case"]["adhesion_energy"].get<double>();
    if (std::abs(eps - 36.81) < 1e-6) physiological.push_back(&a);
    if (eps > largest_eps + 1e-9) {
      largest_eps = eps;
      large.clear();
    }
    if (std::abs(eps - largest_eps) < 1e-9) large.push_back(&a);
  }
  if (physiological.empty() || large.empty() || largest_eps <= 36.81 + 1e-6)
    return missing(10, s, "concentration-dense averages at eps_bar = 36.81 and a large eps_bar");
  const BreakUps p = breakups_of(physiological), l = breakups_of(large);
  const auto shown = [](const BreakUps& b) {
    return fmt::format("{} ({} break-ups in {:.3g} strain units, {} runs)", show(b.rate), b.events, b.strain, b.runs);
  };
  const bool long_enough = std::min(p.shortest, l.shortest) >= min_span;
  const bool above = p.rate.mean - 2 * p.rate.err >= reversible_rate, below = p.rate.mean + 2 * p.rate.err < reversible_rate;
  return {10, s, fmt::format("break-ups per strain unit at phi = 0.46, Ca = 25, over the runs' steady parts: {} at eps_bar = 36.81, {} at eps_bar = {}",
                             shown(p), shown(l), largest_eps),
          fmt::format("each run over at least {} steady strain units; the rates with the larger of the seeds' spread and the counting error (none counts as one): "
                      "reproduced if the physiological case breaks up significantly more than {} times per strain unit and the largest eps_bar at most a tenth as often "
                      "and significantly less; not reproduced if the physiological case breaks up significantly less than {} times",
                      min_span, reversible_rate, reversible_rate),
          !long_enough ? not_resolved
          : above && l.rate.mean <= 0.1 * p.rate.mean && compare(p.rate, l.rate) > 0 ? reproduced
          : below ? not_reproduced : not_resolved};
}

}  // namespace

std::vector<Verdict> check_claims(const Evidence& runs) {
  // Replicas (runs differing only in the placement seed) count as one point each.
  Evidence e = runs;
  for (std::vector<json>* r : {&e.flux_runs, &e.lambda10_runs, &e.dense_runs, &e.capillary_runs})
    *r = analysis::pool_replicas(*r);
  return {claim1(e), claim2(e), claim3(e), claim4(e), claim5(e),
          claim6(e), claim7(e, runs.capillary_runs), claim8(e, runs.lambda10_runs), claim9(e), claim10(runs.dense_runs)};
}

std::string markdown(const std::vector<Verdict>& verdicts, const std::string& profile, const std::string& title) {
  std::string md = fmt::format("# {}\n\n| # | the seed says | we measure | criterion | verdict |\n|---|---|---|---|---|\n",
                               title.empty() ? fmt::format("The seed's claims at profile `{}`", profile) : title);
  for (const Verdict& v : verdicts)
    md += fmt::format("| {} | {} | {} | {} | **{}** |\n", v.claim, v.statement, v.measured, v.criterion, v.verdict);
  return md;
}

}  // namespace rbc::claims
