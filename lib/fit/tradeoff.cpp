#include "fit/tradeoff.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <map>
#include <stdexcept>

#include "analysis/replicas.hpp"
#include "results/average_file.hpp"

namespace rbc::fit {
namespace {

using nlohmann::json;

struct Knob {
  const char* key;
  // Orders values so that the finest comes last.
  bool (*coarser)(const json& a, const json& b);
};

bool larger_finer(const json& a, const json& b) { return a.get<double>() < b.get<double>(); }
bool smaller_finer(const json& a, const json& b) { return a.get<double>() > b.get<double>(); }
bool peskin4_finest(const json& a, const json& b) { return a != "peskin4" && b == "peskin4"; }
bool trt_finest(const json& a, const json& b) { return a != "trt" && b == "trt"; }

const std::vector<Knob>& knobs() {
  static const std::vector<Knob> k{{"radius_lattice", larger_finer}, {"reynolds", smaller_finer},
                                   {"length", larger_finer},         {"kernel", peskin4_finest},
                                   {"collision", trt_finest},        {"tau_out", smaller_finer},
                                   {"strain", larger_finer}};
  return k;
}

using Run = const results::Average*;

// A knob's value in a run's case, L/W for the length (stored in lattice units).
json knob_value(const results::Average& avg, const char* key) {
  if (std::string(key) == "length")
    return std::round(100.0 * static_cast<double>(avg.case_.length) / static_cast<double>(avg.case_.width)) / 100.0;
  return results::to_json(avg.case_).at(key);
}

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

json relative_change(const std::optional<results::Estimate>& x, const std::optional<results::Estimate>& reference) {
  if (!x || !reference) return nullptr;
  const double r = reference->mean;
  return {{"mean", (x->mean - r) / r}, {"stderr", std::hypot(x->stderr_, reference->stderr_) / std::abs(r)}};
}

using Observable = std::optional<results::Estimate> results::Average::*;

json optional_json(const std::optional<results::Estimate>& e) { return e ? results::to_json(*e) : json(nullptr); }

// Replicas: the runs at the centre that differ only in the placement seed. Their spread is
// the run-to-run variation of one realisation (the arrangement of a few cells), the floor below
// which a knob's change is not resolved by single runs.
json replica_spread(const std::vector<Run>& runs, Observable observable) {
  std::vector<double> x, stderrs;
  for (Run r : runs)
    if (const auto& e = r->*observable) {
      x.push_back(e->mean);
      stderrs.push_back(e->stderr_);
    }
  if (x.size() < 2) return nullptr;
  const analysis::Pooled p = analysis::pool_estimate(x, stderrs);
  return {{"mean", p.mean},
          {"relative_sd", p.spread / std::abs(p.mean)},
          {"relative_stderr", p.typical / std::abs(p.mean)}};
}

// One knob value against the knob's finest value, over every case and seed that has both.
struct PairedChanges {
  std::string knob;
  json value, finest;
  std::vector<json> flux, viscosity;  // relative_change of each pair (null where unmeasured)
  std::size_t cases = 0;
};

// Mean of the pairs' changes with its standard error (sample sd / sqrt(pairs)), the sd, and one
// pair's typical error from its two runs' block averages (root mean square): an sd far above
// that error is the runs' trajectories parting, not the knob.
json paired_summary(const std::vector<json>& changes) {
  std::vector<double> x, e;
  for (const json& c : changes)
    if (c.is_object()) {
      x.push_back(c["mean"].get<double>());
      e.push_back(c["stderr"].get<double>());
    }
  if (x.empty()) return nullptr;
  const double n = static_cast<double>(x.size());
  double mean = 0, e2 = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mean += x[k] / n;
    e2 += e[k] * e[k] / n;
  }
  json out = {{"mean", mean}, {"pair_stderr", std::sqrt(e2)}, {"sd", nullptr}, {"stderr", nullptr}};
  if (x.size() > 1) {
    double ss = 0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    const double sd = std::sqrt(ss / (n - 1));
    out["sd"] = sd;
    out["stderr"] = sd / std::sqrt(n);
  }
  return out;
}

}  // namespace

json tradeoff(const std::vector<results::Average>& averages) {
  // Physical cases: runs alike in Ca, lambda, eps_bar and (to 0.02) phi.
  std::map<std::vector<double>, std::vector<Run>> cases;
  for (const results::Average& a : averages) {
    if (!a.cost) throw std::invalid_argument("tradeoff: a run without a recorded cost (rerun it)");
    cases[{a.case_.capillary, a.case_.viscosity_contrast, a.case_.adhesion_energy, std::round(a.hematocrit / 0.02)}]
        .push_back(&a);
  }
  json groups = json::array(), replica_groups = json::array();
  std::vector<PairedChanges> paired;  // in order of first appearance
  for (const auto& [key, runs] : cases) {
    // The centre: each knob's most frequent value (every knob's series passes through it).
    std::map<std::string, json> centre;
    for (const Knob& k : knobs()) {
      std::map<std::string, std::pair<int, json>> count;
      for (Run r : runs) {
        const json v = knob_value(*r, k.key);
        auto& [n, value] = count[v.dump()];
        ++n;
        value = v;
      }
      int best = 0;
      for (const auto& [text, nv] : count)
        if (nv.first > best) {
          best = nv.first;
          centre[k.key] = nv.second;
        }
    }
    // Knob series at the centre's seed (the most frequent one); the other seeds are replicas.
    std::map<std::int64_t, std::vector<Run>> by_seed;
    for (Run r : runs) by_seed[r->case_.seed].push_back(r);
    std::int64_t centre_seed = by_seed.begin()->first;
    for (const auto& [seed, list] : by_seed)
      if (list.size() > by_seed[centre_seed].size()) centre_seed = seed;
    const json case_json = {{"capillary", key[0]}, {"viscosity_contrast", key[1]}, {"adhesion_energy", key[2]},
                            {"hematocrit", runs.front()->hematocrit}};
    // Replicas at the centre, then at each knob value away from it that has several seeds
    // (whether a longer run or a longer channel narrows the spread).
    std::vector<std::pair<std::string, json>> settings{{"", nullptr}};
    for (const Knob& k : knobs()) {
      std::vector<std::string> seen;
      for (Run r : runs) {
        const json v = knob_value(*r, k.key);
        if (v == centre[k.key] || std::find(seen.begin(), seen.end(), v.dump()) != seen.end()) continue;
        seen.push_back(v.dump());
        settings.emplace_back(k.key, v);
      }
    }
    for (const auto& [knob, value] : settings) {
      std::vector<Run> replicas;
      for (Run r : runs) {
        bool alike = true;
        for (const Knob& k : knobs())
          alike = alike && knob_value(*r, k.key) == (k.key == knob ? value : centre[k.key]);
        if (alike) replicas.push_back(r);
      }
      if (replicas.size() > 1)
        replica_groups.push_back({{"case", case_json},
                                  {"knob", knob.empty() ? json(nullptr) : json(knob)},
                                  {"value", value},
                                  {"seeds", replicas.size()},
                                  {"flux_ratio", replica_spread(replicas, &results::Average::flux_ratio)},
                                  {"normalized_viscosity", replica_spread(replicas, &results::Average::normalized_viscosity)}});
    }
    for (const Knob& k : knobs()) {
      // The runs of one seed that differ from the centre in this knob only, coarsest first.
      const auto series_of = [&](std::int64_t seed) {
        std::vector<Run> series;
        for (Run r : runs) {
          bool others_central = r->case_.seed == seed;
          for (const Knob& other : knobs())
            if (std::string(other.key) != k.key) others_central = others_central && knob_value(*r, other.key) == centre[other.key];
          if (others_central) series.push_back(r);
        }
        std::sort(series.begin(), series.end(), [&](Run a, Run b) {
          return k.coarser(knob_value(*a, k.key), knob_value(*b, k.key));
        });
        return series;
      };
      const std::vector<Run> series = series_of(centre_seed);
      if (series.size() < 2) continue;
      const results::Average& finest = *series.back();
      const json finest_value = knob_value(finest, k.key);
      // Every seed's pairs (this value, the finest) for the summary over cases and seeds.
      std::vector<std::string> counted;  // the values this case has added a pair to
      for (const auto& seed_runs : by_seed) {
        const std::vector<Run> own = series_of(seed_runs.first);
        if (own.size() < 2 || knob_value(*own.back(), k.key) != finest_value) continue;
        for (Run r : own) {
          const json value = knob_value(*r, k.key);
          if (value == finest_value) continue;
          auto it = std::find_if(paired.begin(), paired.end(), [&](const PairedChanges& p) {
            return p.knob == k.key && p.value == value && p.finest == finest_value;
          });
          if (it == paired.end()) it = paired.insert(paired.end(), {k.key, value, finest_value, {}, {}, 0});
          it->flux.push_back(relative_change(r->flux_ratio, own.back()->flux_ratio));
          it->viscosity.push_back(relative_change(r->normalized_viscosity, own.back()->normalized_viscosity));
          const std::string tag = k.key + value.dump();
          if (std::find(counted.begin(), counted.end(), tag) == counted.end()) {
            counted.push_back(tag);
            ++it->cases;
          }
        }
      }
      json list = json::array();
      for (Run r : series) {
        const double strain = r->strain;
        list.push_back({{"value", knob_value(*r, k.key)},
                        {"flux_ratio", optional_json(r->flux_ratio)},
                        {"normalized_viscosity", optional_json(r->normalized_viscosity)},
                        {"flux_ratio_change", relative_change(r->flux_ratio, finest.flux_ratio)},
                        {"viscosity_change", relative_change(r->normalized_viscosity, finest.normalized_viscosity)},
                        {"concentration_difference", profile_difference(r->concentration_profile, finest.concentration_profile)},
                        {"cpu_seconds_per_strain", r->cost->cpu_seconds / strain},
                        {"quality", results::to_json(r->quality)},
                        {"strain", strain}});
      }
      groups.push_back({{"case", case_json},
                        {"knob", k.key},
                        {"centre", centre},
                        {"finest", knob_value(finest, k.key)},
                        {"runs", list}});
    }
  }
  if (groups.empty()) throw std::invalid_argument("tradeoff: no knob is varied around a common centre");
  json paired_json = json::array();
  for (const PairedChanges& p : paired)
    paired_json.push_back({{"knob", p.knob},
                           {"value", p.value},
                           {"finest", p.finest},
                           {"pairs", p.flux.size()},
                           {"cases", p.cases},
                           {"flux_ratio_change", paired_summary(p.flux)},
                           {"viscosity_change", paired_summary(p.viscosity)}});
  return {{"fit", "tradeoff"},
          {"model", "one knob at a time around the centre; changes relative to the knob's finest value"},
          {"groups", groups},
          {"replicas", replica_groups},
          {"paired", paired_json}};
}

}  // namespace rbc::fit
