#pragma once
// Selecting the claims' data: estimates out of averages and fits, with the degrees of freedom
// their errors rest on, grouped by the parameters a claim compares over.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "claims/significance.hpp"
#include "results/average.hpp"

namespace rbc::claims {

/// seeds - 1 for a record pooled over two seeds or more ("seeds" lists them), else infinity.
double seeds_dof(const nlohmann::json& record);
double seeds_dof(const results::Average& average);

/// An estimate of an average, pooled or not (not measured where absent): its dof from its seeds.
Measured of_average(const results::Average& average, const std::optional<results::Estimate>& estimate);

/// A fit group's data point: the value `value` and its "stderr", dof from its seeds.
Measured of_point(const nlohmann::json& point, const std::string& value);

/// The fewest dof of the points a fit group rests on: a fitted value is no surer than its
/// least sure point (the cautious end of Satterthwaite's range).
double fit_dof(const nlohmann::json& group);

/// A fitted estimate of a group (null: not measured) with the given dof.
Measured of_fit(const nlohmann::json& group, const std::string& field, double dof);

/// A fit's groups by (Ca, eps_bar).
std::map<double, std::map<double, const nlohmann::json*>> by_ca_eps(const nlohmann::json& fit);

/// The shortest steady span of the runs' (infinity for none).
double shortest_span(const std::vector<results::Average>& runs);

/// Runs grouped into points (results::point_key): a point's seeds together.
std::map<std::string, std::vector<const results::Average*>> points_of(const std::vector<results::Average>& runs);

/// Of a fit group's case.
double capillary(const nlohmann::json& group);
double adhesion(const nlohmann::json& group);
double contrast(const nlohmann::json& group);
double capillary(const results::Average& a);
double adhesion(const results::Average& a);
double contrast(const results::Average& a);

/// "m ± e [lo, hi]", the interval at claims::confidence; "n/a" if not measured.
std::string show(const Measured& m);
/// As show, in per cent.
std::string show_percent(const Measured& m);

}  // namespace rbc::claims
