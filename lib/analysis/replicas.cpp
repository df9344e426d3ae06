#include "analysis/replicas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace rbc::analysis {
namespace {

using nlohmann::json;
using Runs = std::vector<const json*>;

enum class Rule { mean, sum, worst };

bool is_estimate(const json& j) {
  return j.is_object() && j.contains("mean") && j.contains("stderr") && j["mean"].is_number() &&
         j["stderr"].is_number();
}

bool numbers(const json& j) {
  return j.is_array() && std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_number(); });
}

// An object whose "stderr" is an array: a profile, its values beside ("y" is the coordinate).
bool is_profile(const json& j) { return j.is_object() && j.contains("stderr") && numbers(j["stderr"]); }

// Point by point, the one value array with the errors beside it; null if the replicas' profiles
// are not alike (another lattice: cannot happen for runs of one case).
json pool_profile(const Runs& runs) {
  json out = *runs.front();
  const std::size_t size = out["stderr"].size();
  std::string value;
  for (const auto& [name, values] : out.items())
    if (name != "y" && name != "stderr" && numbers(values) && values.size() == size) value = name;
  for (const json* r : runs)
    if (!is_profile(*r) || (*r)["stderr"].size() != size || !r->contains(value) ||
        !numbers((*r)[value]) || (*r)[value].size() != size)
      return nullptr;
  if (!value.empty())
    for (std::size_t i = 0; i < size; ++i) {
      std::vector<double> m, e;
      for (const json* r : runs) {
        m.push_back((*r)[value][i].get<double>());
        e.push_back((*r)["stderr"][i].get<double>());
      }
      const Pooled p = pool_estimate(m, e);
      out[value][i] = p.mean;
      out["stderr"][i] = p.error;
    }
  return out;
}

json pool(const Runs& runs, Rule rule, const std::string& key) {
  const json& first = *runs.front();
  for (const json* r : runs)
    if (r->is_null() || r->type() != first.type()) return nullptr;  // not measured in every run
  if (is_estimate(first) && rule == Rule::mean) {
    std::vector<double> m, e;
    for (const json* r : runs) {
      m.push_back((*r)["mean"].get<double>());
      e.push_back((*r)["stderr"].get<double>());
    }
    const Pooled p = pool_estimate(m, e);
    return {{"mean", p.mean}, {"stderr", p.error}, {"replica_sd", p.spread}};
  }
  if (is_profile(first) && rule == Rule::mean) return pool_profile(runs);
  if (first.is_object()) {
    json out = json::object();
    for (const auto& [name, value] : first.items()) {
      Runs parts;
      for (const json* r : runs) parts.push_back(r->contains(name) ? &(*r)[name] : nullptr);
      if (std::find(parts.begin(), parts.end(), nullptr) != parts.end()) continue;
      Rule inner = name == "cost" ? Rule::sum : name == "quality" ? Rule::worst : rule;
      if (name == "threads") inner = Rule::mean;  // of each run, not summed with the seconds
      out[name] = pool(parts, inner, name);
    }
    return out;
  }
  if (first.is_boolean()) {
    bool all = true;
    for (const json* r : runs) all = all && r->get<bool>();
    return all;
  }
  if (first.is_number() && !first.is_number_integer()) {
    double v = rule == Rule::worst ? first.get<double>() : 0.0;
    bool equal = true;
    for (const json* r : runs) {
      const double x = r->get<double>();
      equal = equal && x == first.get<double>();
      if (rule == Rule::worst) v = std::max(v, x);
      else v += rule == Rule::sum ? x : x / static_cast<double>(runs.size());
    }
    return equal && rule != Rule::sum ? first : json(v);
  }
  if (first.is_number_integer()) {
    // Counts: summed for cost, the fewest blocks for quality, otherwise kept if alike.
    long long v = first.get<long long>();
    long long total = 0;
    bool equal = true;
    for (const json* r : runs) {
      const long long x = r->get<long long>();
      equal = equal && x == first.get<long long>();
      total += x;
      if (rule == Rule::worst) v = key.ends_with("blocks") ? std::min(v, x) : std::max(v, x);
    }
    if (rule == Rule::sum) return total;
    if (rule == Rule::worst || equal) return v;
    return static_cast<double>(total) / static_cast<double>(runs.size());
  }
  return first;  // strings and other arrays: as in the first run
}

}  // namespace

Pooled pool_estimate(const std::vector<double>& means, const std::vector<double>& errors) {
  if (means.size() < 2 || errors.size() != means.size())
    throw std::invalid_argument("pool_estimate: needs two or more means, each with its error");
  const auto n = static_cast<double>(means.size());
  double mean = 0, within = 0, typical = 0;
  for (std::size_t k = 0; k < means.size(); ++k) {
    mean += means[k] / n;
    within += errors[k] * errors[k] / n;
    typical += errors[k] / n;
  }
  double between = 0;
  for (const double m : means) between += (m - mean) * (m - mean) / (n - 1);
  return {mean, std::sqrt(std::max(between, within) / n), std::sqrt(between), typical};
}

std::string point_key(const json& average) {
  json point = average.contains("case") ? average["case"] : json::object();
  point.erase("seed");
  // The cell count fixes the achieved hematocrit; both, as files from before either exist.
  for (const char* k : {"hematocrit", "cells"}) point[std::string("@") + k] = average.contains(k) ? average[k] : json();
  return point.dump();
}

std::vector<json> pool_replicas(const std::vector<json>& averages) {
  std::vector<std::string> order;
  std::map<std::string, Runs> points;
  for (const json& a : averages) {
    const std::string key = point_key(a);
    if (!points.contains(key)) order.push_back(key);
    points[key].push_back(&a);
  }
  std::vector<json> out;
  for (const std::string& key : order) {
    const Runs& runs = points[key];
    json seeds = json::array();
    for (const json* r : runs) {
      const json seed = r->contains("case") ? (*r)["case"].value("seed", std::int64_t{1}) : 1;
      // The same run twice would pass for two replicas that agree: an error bar too small.
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        throw std::invalid_argument(fmt::format(
            "two averages of one point with the same placement seed {} (the same run given twice?): {}",
            seed.dump(), (*r)["case"].dump()));
      seeds.push_back(seed);
    }
    json p = runs.size() == 1 ? *runs.front() : pool(runs, Rule::mean, "");
    if (p.contains("case")) p["case"].erase("seed");
    p["seeds"] = seeds;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rbc::analysis
