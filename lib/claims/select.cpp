#include "claims/select.hpp"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <limits>
#include <set>

#include "results/optimum_fit_file.hpp"
#include "results/pool.hpp"

namespace rbc::claims {

Measured of_average(const results::Average& average, const std::optional<results::Estimate>& e) {
  return e ? Measured{e->mean, e->stderr_, results::error_dof(average)} : Measured{};
}

Measured of_point(const results::FitPoint& point) { return {point.y, point.stderr_, point.dof}; }

double fit_dof(const results::FitGroup& group) {
  double dof = std::numeric_limits<double>::infinity();
  for (const results::FitPoint& d : group.data) dof = std::min(dof, d.dof);
  return dof;
}

bool fit_misses_its_data(const results::FitGroup& group) {
  if (!group.chi2_per_dof || group.data.size() <= group.coefficients.size()) return false;
  const auto dof = static_cast<double>(group.data.size() - group.coefficients.size());
  return *group.chi2_per_dof * dof > gsl_cdf_chisq_Pinv(confidence, dof);
}

Measured of_star(const results::FitGroup& group) {
  return group.star ? Measured{group.star->mean, group.star->stderr_, group.star_dof} : Measured{};
}

Measured of_extreme(const results::FitGroup& group) {
  return group.extreme ? Measured{group.extreme->mean, group.extreme->stderr_, group.extreme_dof} : Measured{};
}

Measured of_data_star(const results::FitGroup& group) {
  return group.data_star ? Measured{group.data_star->mean, group.data_star->stderr_, group.data_star_dof} : Measured{};
}

std::map<double, std::map<double, const results::FitGroup*>> by_ca_eps(const results::OptimumFit& fit) {
  std::map<double, std::map<double, const results::FitGroup*>> m;
  for (const results::FitGroup& g : fit.groups) m[capillary(g)][adhesion(g)] = &g;
  return m;
}

std::string left_out_text(const std::vector<const results::IncompleteGroup*>& groups, const char* variable) {
  if (groups.empty()) return "";
  std::string named;
  for (const results::IncompleteGroup* g : groups)
    named += fmt::format("{}{} ({})", named.empty() ? "" : "; ", results::group_name(g->key), g->why);
  return fmt::format("; {} groups left out, their {} range incomplete: {}", groups.size(), variable, named);
}

std::vector<const results::Average*> points_to_come(const std::vector<results::Average>& finished,
                                                    const std::vector<results::Average>& pending) {
  std::set<std::string> done, named;
  for (const results::Average& a : finished) done.insert(results::point_key(a));
  std::vector<const results::Average*> out;
  for (const results::Average& a : pending) {
    const std::string key = results::point_key(a);
    if (!done.contains(key) && named.insert(key).second) out.push_back(&a);
  }
  return out;
}

std::string to_come_text(const std::vector<const results::Average*>& points, std::size_t named) {
  if (points.empty()) return "";
  std::string list;
  for (std::size_t k = 0; k < std::min(named, points.size()); ++k) {
    const results::Average& a = *points[k];
    list += fmt::format("{}Ca {}, lambda {}, eps_bar {}, phi {:.2f}", k ? "; " : "", capillary(a), contrast(a), adhesion(a), a.hematocrit);
  }
  return fmt::format("; {} points still to come: {}{}", points.size(), list, points.size() > named ? "; ..." : "");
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

double capillary(const results::FitGroup& g) { return g.key.case_.capillary; }
double adhesion(const results::FitGroup& g) { return g.key.case_.adhesion_energy; }
double contrast(const results::FitGroup& g) { return g.key.case_.viscosity_contrast; }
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
