#include "fit/optima.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "results/average_file.hpp"
#include "results/pool.hpp"
#include "fit/extremum.hpp"
#include "fit/polynomial_fit.hpp"

namespace rbc::fit {
namespace {

using nlohmann::json;

json estimate(double mean, double err) { return {{"mean", mean}, {"stderr", err}}; }

struct Point {
  double x, y, sigma;
  std::vector<long> seeds;                ///< placement seeds pooled into the point (from averages)
  std::optional<double> replica_sd;  ///< their spread, with two seeds or more
};

// A pooled average's point: its seeds and their spread go into the fit's data.
Point pooled_point(double x, const results::Average& average, const results::Estimate& estimate) {
  return {x, estimate.mean, estimate.stderr_, average.seeds, estimate.replica_sd};
}

// A pooled point's case, the key runs are grouped by.
json case_key(const results::Average& a) {
  json c = results::to_json(a.case_);
  c.erase("seed");
  return c;
}

// The estimate a fit needs of an average (refused where it was not measured).
const results::Estimate& measured(const std::optional<results::Estimate>& e, const char* name, std::size_t input) {
  if (!e) throw std::invalid_argument(fmt::format("input {}: no \"{}\"", input, name));
  return *e;
}

// The case without the named fields: the key runs are grouped by.
json key_without(json c, std::initializer_list<const char*> drop) {
  for (const char* k : drop) c.erase(k);
  return c;
}

// Fits one group and describes it; `log_x`: x is ln of the reported variable.
json fit_group(const json& key, std::vector<Point> points, const std::vector<int>& powers,
               int kind, bool log_x, const char* variable, const char* value) {
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  json g;
  g["case"] = key;
  g["points"] = points.size();
  json data = json::array();
  for (const Point& p : points) {
    json d{{variable, log_x ? std::exp(p.x) : p.x}, {value, p.y}, {"stderr", p.sigma}};
    if (!p.seeds.empty()) d["seeds"] = p.seeds;
    if (p.replica_sd) d["replica_sd"] = *p.replica_sd;
    data.push_back(d);
  }
  g["data"] = data;
  g[std::string(variable) + "_star"] = nullptr;
  g[std::string(value) + "_extreme"] = nullptr;
  if (points.size() <= powers.size()) {
    g["shape"] = "too few points";
    return g;
  }
  std::vector<double> x, y, s;
  for (const Point& p : points) {
    x.push_back(p.x);
    y.push_back(p.y);
    s.push_back(p.sigma);
  }
  const PolynomialFit f = fit_polynomial(x, y, s, powers);
  const Extremum e = find_extremum(f, x.front(), x.back(), kind);
  g["coefficients"] = f.coefficients;
  g["chi2_per_dof"] = f.chi2 / f.dof;
  g["shape"] = e.shape;
  if (e.shape == "interior") {
    g[std::string(variable) + "_star"] =
        log_x ? estimate(std::exp(e.x), std::exp(e.x) * e.x_err) : estimate(e.x, e.x_err);
    g[std::string(value) + "_extreme"] = estimate(e.y, e.y_err);
  }
  return g;
}

}  // namespace

json optimal_hematocrit(const std::vector<results::Average>& runs) {
  const std::vector<results::Average> averages = results::pool_replicas(runs);
  std::map<std::string, std::pair<json, std::vector<Point>>> groups;
  for (std::size_t i = 0; i < averages.size(); ++i) {
    const results::Average& a = averages[i];
    const double phi = a.hematocrit;
    if (phi <= 0) continue;  // the cell-free channel: Qc = 0 by definition, not a data point
    const json key = case_key(a);
    auto& [k, points] = groups[key.dump()];
    k = key;
    points.push_back(pooled_point(phi, a, measured(a.flux_ratio, "flux_ratio", i + 1)));
  }
  json out{{"fit", "optimal_hematocrit"},
           {"model", "Qc/Q0 = phi (a0 + a1 phi [+ a2 phi^2 with 5 points or more]), weighted by the flux errors"},
           {"groups", json::array()}};
  for (auto& [name, group] : groups) {
    const std::vector<int> powers =
        group.second.size() >= 5 ? std::vector<int>{1, 2, 3} : std::vector<int>{1, 2};
    out["groups"].push_back(fit_group(group.first, group.second, powers, +1, false, "phi", "flux_ratio"));
  }
  return out;
}

json optimal_adhesion(const json& hematocrit_fit) {
  if (hematocrit_fit.value("fit", "") != "optimal_hematocrit")
    throw std::invalid_argument("optimal adhesion needs an optimal_hematocrit fit");
  std::map<std::string, std::pair<json, std::vector<Point>>> groups;
  for (const json& g : hematocrit_fit["groups"]) {
    const double eps = g["case"]["adhesion_energy"].get<double>();
    if (eps <= 0 || g["flux_ratio_extreme"].is_null()) continue;
    const json key = key_without(g["case"], {"adhesion_energy", "reynolds"});
    auto& [k, points] = groups[key.dump()];
    k = key;
    points.push_back({std::log(eps), g["flux_ratio_extreme"]["mean"].get<double>(),
                      g["flux_ratio_extreme"]["stderr"].get<double>(), {}, std::nullopt});
  }
  json out{{"fit", "optimal_adhesion"},
           {"model", "max Qc/Q0 = b0 + b1 x + b2 x^2, x = ln eps_bar (eps_bar > 0, groups with an interior phi*)"},
           {"groups", json::array()}};
  for (auto& [name, group] : groups)
    out["groups"].push_back(
        fit_group(group.first, group.second, {0, 1, 2}, +1, true, "adhesion_energy", "max_flux_ratio"));
  return out;
}

json minimal_viscosity(const std::vector<results::Average>& runs) {
  const std::vector<results::Average> averages = results::pool_replicas(runs);
  std::map<std::string, std::pair<json, std::vector<Point>>> groups;
  for (std::size_t i = 0; i < averages.size(); ++i) {
    const results::Average& a = averages[i];
    const double eps = a.case_.adhesion_energy;
    if (eps <= 0) continue;
    json key = key_without(case_key(a), {"adhesion_energy", "reynolds"});
    key["hematocrit"] = std::round(a.hematocrit * 1e3) / 1e3;
    auto& [k, points] = groups[key.dump()];
    k = key;
    points.push_back(pooled_point(std::log(eps), a, measured(a.normalized_viscosity, "normalized_viscosity", i + 1)));
  }
  json out{{"fit", "minimal_viscosity"},
           {"model", "[eta] = c0 + c1 x + c2 x^2, x = ln eps_bar (eps_bar > 0); weighted by the errors"},
           {"groups", json::array()}};
  for (auto& [name, group] : groups)
    out["groups"].push_back(fit_group(group.first, group.second, {0, 1, 2}, -1, true,
                                      "adhesion_energy", "normalized_viscosity"));
  return out;
}

}  // namespace rbc::fit
