#include "claims/select.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "results/pool.hpp"

namespace rbc::claims {

using nlohmann::json;

double seeds_dof(const json& record) {
  const std::size_t n = record.contains("seeds") && record["seeds"].is_array() ? record["seeds"].size() : 0;
  return n >= 2 ? static_cast<double>(n - 1) : std::numeric_limits<double>::infinity();
}

double seeds_dof(const results::Average& a) {
  return a.seeds.size() >= 2 ? static_cast<double>(a.seeds.size() - 1) : std::numeric_limits<double>::infinity();
}

namespace {
Measured estimate(const json& e, double dof) {
  if (!e.is_object() || !e.contains("mean") || !e["mean"].is_number() || !e["stderr"].is_number()) return {};
  return {e["mean"].get<double>(), e["stderr"].get<double>(), dof};
}
}  // namespace

Measured of_average(const results::Average& average, const std::optional<results::Estimate>& e) {
  return e ? Measured{e->mean, e->stderr_, seeds_dof(average)} : Measured{};
}

Measured of_point(const json& point, const std::string& value) {
  if (!point.contains(value) || !point[value].is_number()) return {};
  return {point[value].get<double>(), point["stderr"].get<double>(), seeds_dof(point)};
}

double fit_dof(const json& group) {
  double dof = std::numeric_limits<double>::infinity();
  if (group.contains("data"))
    for (const json& d : group["data"]) dof = std::min(dof, seeds_dof(d));
  return dof;
}

Measured of_fit(const json& group, const std::string& field, double dof) {
  return group.contains(field) ? estimate(group[field], dof) : Measured{};
}

std::map<double, std::map<double, const json*>> by_ca_eps(const json& fit) {
  std::map<double, std::map<double, const json*>> m;
  if (fit.is_object() && fit.contains("groups"))
    for (const json& g : fit["groups"]) m[capillary(g)][adhesion(g)] = &g;
  return m;
}

double shortest_span(const std::vector<results::Average>& runs) {
  double s = std::numeric_limits<double>::infinity();
  for (const results::Average& r : runs) s = std::min(s, r.steady_span());
  return s;
}

std::map<std::string, std::vector<const results::Average*>> points_of(const std::vector<results::Average>& runs) {
  std::map<std::string, std::vector<const results::Average*>> points;
  for (const results::Average& a : runs) points[results::point_key(a)].push_back(&a);
  return points;
}

double capillary(const json& a) { return a["case"]["capillary"].get<double>(); }
double adhesion(const json& a) { return a["case"]["adhesion_energy"].get<double>(); }
double contrast(const json& a) { return a["case"].value("viscosity_contrast", 1.0); }
double capillary(const results::Average& a) { return a.case_.capillary; }
double adhesion(const results::Average& a) { return a.case_.adhesion_energy; }
double contrast(const results::Average& a) { return a.case_.viscosity_contrast; }

std::string show(const Measured& m) {
  if (!m.ok()) return "n/a";
  const Interval i = interval(m);
  return fmt::format("{:.3g} ± {:.2g} [{:.3g}, {:.3g}]", m.mean, m.err, i.lo, i.hi);
}

std::string show_percent(const Measured& m) {
  if (!m.ok()) return "n/a";
  const Interval i = interval(m);
  return fmt::format("{:+.0f} ± {:.0f} % [{:+.0f}, {:+.0f}]", 100 * m.mean, 100 * m.err, 100 * i.lo, 100 * i.hi);
}

}  // namespace rbc::claims
