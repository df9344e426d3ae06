// Figure "flux-adhesion" (the seed's Fig. 5): the maximal Qc/Q0 over phi against eps_bar, one
// curve per Ca; "adhesion-range" is the same figure over the extended ladder of
// study/adhesion-range.toml. Points: each group's maximum where its data peak in phi (rbc-fit
// hematocrit's data_extreme, fit/data_extreme.hpp; groups whose highest point is an end of the
// phi range have none and are left out), the values rbc-fit adhesion fits and claim 3 judges;
// curves: that fit's quadratic in ln eps_bar, with eps_bar* marked where it is interior.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "plot/figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> flux_adhesion_figure(const std::string& name, const Inputs& in, const std::string& dir) {
  using results::OptimumKind;
  if (in.optima.size() != 2 || !in.tradeoffs.empty() || !in.averages.empty() || !in.raws.empty() ||
      in.optima[0].kind == in.optima[1].kind)
    throw std::invalid_argument("figure " + name + " takes one optimal_hematocrit and one optimal_adhesion fit");
  const bool first_maxima = in.optima[0].kind == OptimumKind::optimal_hematocrit;
  const results::OptimumFit& maxima = in.optima[first_maxima ? 0 : 1];
  const results::OptimumFit& adhesion = in.optima[first_maxima ? 1 : 0];
  if (maxima.kind != OptimumKind::optimal_hematocrit || adhesion.kind != OptimumKind::optimal_adhesion)
    throw std::invalid_argument("figure " + name + " takes one optimal_hematocrit and one optimal_adhesion fit");

  std::map<double, std::vector<std::array<double, 3>>> points;  // Ca -> (eps_bar, max, err)
  double min_positive = 0.0;
  for (const results::FitGroup& g : maxima.groups) {
    if (!g.data_extreme) continue;
    const double eps = g.key.case_.adhesion_energy;
    points[g.key.case_.capillary].push_back({eps, g.data_extreme->mean, g.data_extreme->stderr_});
    if (eps > 0 && (min_positive == 0.0 || eps < min_positive)) min_positive = eps;
  }
  if (points.empty())
    throw std::invalid_argument("figure " + name + ": no group of the hematocrit fit peaks inside its phi range");
  const std::string data_path = dir + "/" + name + ".dat", fit_path = dir + "/" + name + "-fit.dat";
  std::ofstream data(data_path), curves(fit_path);
  data << "# eps_bar, max Qc/Q0, stderr: one block per Ca\n";
  curves << "# per Ca: the fitted curve (eps_bar, max Qc/Q0), then eps_bar* (x, y, x error)\n";
  std::string labels;
  for (auto& [ca, list] : points) {
    std::sort(list.begin(), list.end());
    for (const auto& [x, y, e] : list) data << fmt::format("{:.8g} {:.8g} {:.4g}\n", x, y, e);
    data << "\n\n";
    labels += fmt::format("{}{}", labels.empty() ? "" : " ", ca);
    const results::FitGroup* group = nullptr;
    for (const results::FitGroup& g : adhesion.groups)
      if (g.key.case_.capillary == ca && !g.coefficients.empty()) group = &g;
    if (group) {
      const double lo = group->data.front().x, hi = group->data.back().x;
      for (int s = 0; s <= 60; ++s) {
        const double x = lo * std::pow(hi / lo, s / 60.0), t = std::log(x);
        double y = 0, tp = 1;
        for (const double b : group->coefficients) {
          y += b * tp;
          tp *= t;
        }
        curves << fmt::format("{:.6g} {:.6g}\n", x, y);
      }
    } else {
      curves << "nan nan\n";
    }
    curves << "\n\n";
    if (group && group->star && group->extreme)
      curves << fmt::format("{:.6g} {:.6g} {:.4g}\n", group->star->mean, group->extreme->mean, group->star->stderr_);
    else
      curves << "nan nan nan\n";
    curves << "\n\n";
  }
  if (!data || !curves) throw std::runtime_error(data_path + ": cannot write");
  return {{"table", "'" + data_path + "'"},
          {"fit_table", "'" + fit_path + "'"},
          {"curves", std::to_string(points.size())},
          {"curve_labels", "'" + labels + "'"},
          {"min_positive_x", fmt::format("{:.6g}", min_positive > 0 ? min_positive : 1.0)}};
}

}  // namespace rbc::plot
