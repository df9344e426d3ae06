#include "fit/tradeoff.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <map>
#include <stdexcept>
#include <variant>

#include "analysis/replicas.hpp"
#include "results/tradeoff.hpp"

namespace rbc::fit {
namespace {

using results::KnobValue;

double number(const KnobValue& v) { return std::get<double>(v); }
bool larger_finer(const KnobValue& a, const KnobValue& b) { return number(a) < number(b); }
bool smaller_finer(const KnobValue& a, const KnobValue& b) { return number(a) > number(b); }
bool peskin4_finest(const KnobValue& a, const KnobValue& b) { return a != KnobValue("peskin4") && b == KnobValue("peskin4"); }
bool trt_finest(const KnobValue& a, const KnobValue& b) { return a != KnobValue("trt") && b == KnobValue("trt"); }

struct Knob {
  const char* key;
  KnobValue (*of)(const results::Case&);
  // Orders values so that the finest comes last.
  bool (*coarser)(const KnobValue& a, const KnobValue& b);
};

const std::vector<Knob>& knobs() {
  static const std::vector<Knob> k{
      {"radius_lattice", [](const results::Case& c) -> KnobValue { return c.radius_lattice; }, larger_finer},
      {"reynolds", [](const results::Case& c) -> KnobValue { return c.reynolds; }, smaller_finer},
      // L/W, to two digits (the case stores lattice units).
      {"length", [](const results::Case& c) -> KnobValue {
         return std::round(100.0 * static_cast<double>(c.length) / static_cast<double>(c.width)) / 100.0;
       }, larger_finer},
      {"kernel", [](const results::Case& c) -> KnobValue { return c.kernel; }, peskin4_finest},
      {"collision", [](const results::Case& c) -> KnobValue { return c.collision; }, trt_finest},
      {"tau_out", [](const results::Case& c) -> KnobValue { return c.tau_out; }, smaller_finer},
      {"strain", [](const results::Case& c) -> KnobValue { return c.strain; }, larger_finer}};
  return k;
}

using Run = const results::Average*;

KnobValue knob_value(const results::Average& avg, const Knob& k) { return k.of(avg.case_); }

// Relative L2 difference of two concentration profiles on their own y/W grids (b interpolated
// onto a's), against b's mean.
double profile_difference(const results::Profile& a, const results::Profile& b) {
  const std::vector<double>&ya = a.y, &pa = a.value, &yb = b.y, &pb = b.value;
  if (ya.empty() || yb.size() < 2) return NAN;
  double sum = 0, norm = 0;
  for (std::size_t k = 0; k < ya.size(); ++k) {
    const auto it = std::lower_bound(yb.begin(), yb.end(), ya[k]);
    const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - yb.begin()), 1, yb.size() - 1);
    const double t = std::clamp((ya[k] - yb[j - 1]) / (yb[j] - yb[j - 1]), 0.0, 1.0);
    const double interpolated = pb[j - 1] + t * (pb[j] - pb[j - 1]);
    sum += (pa[k] - interpolated) * (pa[k] - interpolated);
    norm += interpolated;
  }
  const double mean = norm / static_cast<double>(ya.size());
  return mean > 0 ? std::sqrt(sum / static_cast<double>(ya.size())) / mean : NAN;
}

std::optional<results::Estimate> relative_change(const std::optional<results::Estimate>& x,
                                                 const std::optional<results::Estimate>& reference) {
  if (!x || !reference) return std::nullopt;
  const double r = reference->mean;
  return results::Estimate{(x->mean - r) / r, std::hypot(x->stderr_, reference->stderr_) / std::abs(r), std::nullopt};
}

using Observable = std::optional<results::Estimate> results::Average::*;

// Replicas: the runs at the centre that differ only in the placement seed. Their spread is
// the run-to-run variation of one realisation (the arrangement of a few cells), the floor below
// which a knob's change is not resolved by single runs.
std::optional<results::ReplicaSpread> replica_spread(const std::vector<Run>& runs, Observable observable) {
  std::vector<double> x, stderrs;
  for (Run r : runs)
    if (const auto& e = r->*observable) {
      x.push_back(e->mean);
      stderrs.push_back(e->stderr_);
    }
  if (x.size() < 2) return std::nullopt;
  const analysis::Pooled p = analysis::pool_estimate(x, stderrs);
  return results::ReplicaSpread{p.mean, p.spread / std::abs(p.mean), p.typical / std::abs(p.mean)};
}

// One knob value against the knob's finest value, over every case and seed that has both.
struct PairedChanges {
  std::string knob;
  KnobValue value, finest;
  std::vector<std::optional<results::Estimate>> flux, viscosity;  // each pair's relative change
  std::size_t cases = 0;
};

// Mean of the pairs' changes with its standard error (sample sd / sqrt(pairs)), the sd, and one
// pair's typical error from its two runs' block averages (root mean square): an sd far above
// that error is the runs' trajectories parting, not the knob.
std::optional<results::PairedSummary> paired_summary(const std::vector<std::optional<results::Estimate>>& changes) {
  std::vector<double> x, e;
  for (const auto& c : changes)
    if (c) {
      x.push_back(c->mean);
      e.push_back(c->stderr_);
    }
  if (x.empty()) return std::nullopt;
  const double n = static_cast<double>(x.size());
  double mean = 0, e2 = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mean += x[k] / n;
    e2 += e[k] * e[k] / n;
  }
  results::PairedSummary out{mean, std::sqrt(e2), std::nullopt, std::nullopt};
  if (x.size() > 1) {
    double ss = 0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    const double sd = std::sqrt(ss / (n - 1));
    out.sd = sd;
    out.stderr_ = sd / std::sqrt(n);
  }
  return out;
}

}  // namespace

results::Tradeoff tradeoff(const std::vector<results::Average>& averages) {
  // Physical cases: runs alike in Ca, lambda, eps_bar and (to 0.02) phi.
  std::map<std::vector<double>, std::vector<Run>> cases;
  for (const results::Average& a : averages) {
    if (!a.cost) throw std::invalid_argument("tradeoff: a run without a recorded cost (rerun it)");
    cases[{a.case_.capillary, a.case_.viscosity_contrast, a.case_.adhesion_energy, std::round(a.hematocrit / 0.02)}]
        .push_back(&a);
  }
  results::Tradeoff out;
  out.model = "one knob at a time around the centre; changes relative to the knob's finest value";
  std::vector<PairedChanges> paired;  // in order of first appearance
  for (const auto& [key, runs] : cases) {
    // The centre: each knob's most frequent value (every knob's series passes through it).
    std::map<std::string, KnobValue> centre;
    for (const Knob& k : knobs()) {
      std::map<KnobValue, int> count;
      for (Run r : runs) ++count[knob_value(*r, k)];
      int best = 0;
      for (const auto& [value, n] : count)
        if (n > best) {
          best = n;
          centre[k.key] = value;
        }
    }
    // Knob series at the centre's seed (the most frequent one); the other seeds are replicas.
    std::map<std::int64_t, std::vector<Run>> by_seed;
    for (Run r : runs) by_seed[r->case_.seed].push_back(r);
    std::int64_t centre_seed = by_seed.begin()->first;
    for (const auto& [seed, list] : by_seed)
      if (list.size() > by_seed[centre_seed].size()) centre_seed = seed;
    const results::TradeoffCase physical{key[0], key[1], key[2], runs.front()->hematocrit};
    // Replicas at the centre, then at each knob value away from it that has several seeds
    // (whether a longer run or a longer channel narrows the spread).
    std::vector<std::pair<std::string, KnobValue>> settings{{"", 0.0}};
    for (const Knob& k : knobs()) {
      std::vector<KnobValue> seen;
      for (Run r : runs) {
        const KnobValue v = knob_value(*r, k);
        if (v == centre[k.key] || std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
        seen.push_back(v);
        settings.emplace_back(k.key, v);
      }
    }
    for (const auto& [knob, value] : settings) {
      std::vector<Run> replicas;
      for (Run r : runs) {
        bool alike = true;
        for (const Knob& k : knobs())
          alike = alike && knob_value(*r, k) == (k.key == knob ? value : centre[k.key]);
        if (alike) replicas.push_back(r);
      }
      if (replicas.size() > 1)
        out.replicas.push_back({physical,
                                knob.empty() ? std::nullopt : std::optional<std::string>(knob),
                                knob.empty() ? std::nullopt : std::optional<KnobValue>(value),
                                replicas.size(),
                                replica_spread(replicas, &results::Average::flux_ratio),
                                replica_spread(replicas, &results::Average::normalized_viscosity)});
    }
    for (const Knob& k : knobs()) {
      // The runs of one seed that differ from the centre in this knob only, coarsest first.
      const auto series_of = [&](std::int64_t seed) {
        std::vector<Run> series;
        for (Run r : runs) {
          bool others_central = r->case_.seed == seed;
          for (const Knob& other : knobs())
            if (std::string(other.key) != k.key) others_central = others_central && knob_value(*r, other) == centre[other.key];
          if (others_central) series.push_back(r);
        }
        std::sort(series.begin(), series.end(), [&](Run a, Run b) {
          return k.coarser(knob_value(*a, k), knob_value(*b, k));
        });
        return series;
      };
      const std::vector<Run> series = series_of(centre_seed);
      if (series.size() < 2) continue;
      const results::Average& finest = *series.back();
      const KnobValue finest_value = knob_value(finest, k);
      // Every seed's pairs (this value, the finest) for the summary over cases and seeds.
      std::vector<KnobValue> counted;  // the values this case has added a pair to
      for (const auto& seed_runs : by_seed) {
        const std::vector<Run> own = series_of(seed_runs.first);
        if (own.size() < 2 || knob_value(*own.back(), k) != finest_value) continue;
        for (Run r : own) {
          const KnobValue value = knob_value(*r, k);
          if (value == finest_value) continue;
          auto it = std::find_if(paired.begin(), paired.end(), [&](const PairedChanges& p) {
            return p.knob == k.key && p.value == value && p.finest == finest_value;
          });
          if (it == paired.end()) it = paired.insert(paired.end(), {k.key, value, finest_value, {}, {}, 0});
          it->flux.push_back(relative_change(r->flux_ratio, own.back()->flux_ratio));
          it->viscosity.push_back(relative_change(r->normalized_viscosity, own.back()->normalized_viscosity));
          if (std::find(counted.begin(), counted.end(), value) == counted.end()) {
            counted.push_back(value);
            ++it->cases;
          }
        }
      }
      results::KnobSeries group{physical, k.key, {}, finest_value, {}};
      group.centre = centre;
      for (Run r : series) {
        const double strain = r->strain;
        const double l2 = profile_difference(r->concentration_profile, finest.concentration_profile);
        group.runs.push_back({knob_value(*r, k), r->flux_ratio, r->normalized_viscosity,
                              relative_change(r->flux_ratio, finest.flux_ratio),
                              relative_change(r->normalized_viscosity, finest.normalized_viscosity),
                              std::isfinite(l2) ? std::optional<double>(l2) : std::nullopt,
                              r->cost->cpu_seconds / strain, r->quality, strain});
      }
      out.groups.push_back(std::move(group));
    }
  }
  if (out.groups.empty()) throw std::invalid_argument("tradeoff: no knob is varied around a common centre");
  for (const PairedChanges& p : paired)
    out.paired.push_back({p.knob, p.value, p.finest, p.flux.size(), p.cases,
                          paired_summary(p.flux), paired_summary(p.viscosity)});
  return out;
}

}  // namespace rbc::fit
