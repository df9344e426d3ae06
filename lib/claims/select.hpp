#pragma once
// Selecting the claims' data: estimates out of averages and fits, with the degrees of freedom
// their errors rest on, grouped by the parameters a claim compares over.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "claims/significance.hpp"
#include "results/average.hpp"
#include "results/optimum_fit.hpp"

namespace rbc::claims {

/// An estimate of an average, pooled or not (not measured where absent): its dof from its seeds.
Measured of_average(const results::Average& average, const std::optional<results::Estimate>& estimate);

/// A fit group's data point, with its dof (results::FitPoint::dof).
Measured of_point(const results::FitPoint& point);

/// The fewest dof of the points a fit group rests on: what the group's data, point by point,
/// rest on (and the seeds a point has, for a projection of the seeds needed).
double fit_dof(const results::FitGroup& group);

/// Whether the group's data reject its fit: chi^2 beyond its quantile at the claims' confidence
/// for the residual dof. Its extreme then lies where the model puts it, not where the data do
/// (the Birge ratio widens the errors, it does not move the vertex).
bool fit_misses_its_data(const results::FitGroup& group);

/// A group's fitted extreme: where it lies (star) and its value there, each with the effective
/// dof the fit gave its error (absent: not measured).
Measured of_star(const results::FitGroup& group);
Measured of_extreme(const results::FitGroup& group);
/// Where the group's data put the extreme (fit/data_extreme.hpp: its error and dof from a
/// bootstrap; absent: not measured).
Measured of_data_star(const results::FitGroup& group);

/// A fit's groups by (Ca, eps_bar).
std::map<double, std::map<double, const results::FitGroup*>> by_ca_eps(const results::OptimumFit& fit);

/// The groups a fit left out (results::IncompleteGroup) that `bears` on a claim, and their
/// text for the verdict: "; 2 groups left out, their <variable> range incomplete: Ca 9, lambda 1,
/// eps_bar 158 (pending at phi 0.35); ..." (empty for none).
template <class Bears>
std::vector<const results::IncompleteGroup*> left_out(const results::OptimumFit& fit, Bears bears) {
  std::vector<const results::IncompleteGroup*> out;
  for (const results::IncompleteGroup& g : fit.incomplete)
    if (bears(g.key)) out.push_back(&g);
  return out;
}
std::string left_out_text(const std::vector<const results::IncompleteGroup*>& groups, const char* variable);

/// The points of `pending` (runs still to finish) that no run of `finished` shares
/// (results::point_key: the case without the seed): the points still to come, one run each.
std::vector<const results::Average*> points_to_come(const std::vector<results::Average>& finished,
                                                    const std::vector<results::Average>& pending);
/// "; 3 points still to come: Ca 90, lambda 1, eps_bar 36.81, phi 0.40; ..." (empty for none;
/// the first `named` are named).
std::string to_come_text(const std::vector<const results::Average*>& points, std::size_t named = 3);

/// The shortest steady span of the runs' (infinity for none).
double shortest_span(const std::vector<results::Average>& runs);

/// Runs grouped into points (results::point_key): a point's seeds together.
std::map<std::string, std::vector<const results::Average*>> points_of(const std::vector<results::Average>& runs);

/// Of a fit group's case.
double capillary(const results::FitGroup& group);
double adhesion(const results::FitGroup& group);
double contrast(const results::FitGroup& group);
double capillary(const results::Average& a);
double adhesion(const results::Average& a);
double contrast(const results::Average& a);

/// "m ± e [lo, hi]", the interval at claims::confidence; "n/a" if not measured.
std::string show(const Measured& m);
/// As show, in per cent.
std::string show_percent(const Measured& m);

}  // namespace rbc::claims
