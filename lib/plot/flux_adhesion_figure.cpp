// Figure "flux-adhesion" (the seed's Fig. 5): the maximal Qc/Q0 over phi against eps_bar, one
// curve per Ca; "adhesion-range" is the same figure over the extended ladder of
// study/adhesion-range.toml. Points: each group's fitted maximum (rbc-fit hematocrit; groups whose flux has
// no interior maximum have none and are left out); curves: the quadratic in ln eps_bar of
// rbc-fit adhesion over its points, with eps_bar* marked where it is interior.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "plot/figure.hpp"

namespace rbc::plot {

using nlohmann::json;

std::map<std::string, std::string> flux_adhesion_figure(const std::string& name, const Inputs& in, const std::string& dir) {
  const auto kind = [](const json& d) {
    return d.contains("fit") && d["fit"].is_string() ? d["fit"].get<std::string>() : std::string();
  };
  if (in.fits.size() != 2 || !in.averages.empty() || !in.raws.empty() || kind(in.fits[0]) == kind(in.fits[1]))
    throw std::invalid_argument("figure " + name + " takes one optimal_hematocrit and one optimal_adhesion fit");
  const bool first_maxima = kind(in.fits[0]) == "optimal_hematocrit";
  const json& maxima_file = in.fits[first_maxima ? 0 : 1];
  const json& adhesion_file = in.fits[first_maxima ? 1 : 0];
  if (kind(maxima_file) != "optimal_hematocrit" || kind(adhesion_file) != "optimal_adhesion")
    throw std::invalid_argument("figure " + name + " takes one optimal_hematocrit and one optimal_adhesion fit");
  const json* maxima = &maxima_file;
  const json* adhesion = &adhesion_file;

  std::map<double, std::vector<std::array<double, 3>>> points;  // Ca -> (eps_bar, max, err)
  double min_positive = 0.0;
  for (const json& g : (*maxima)["groups"]) {
    if (g["flux_ratio_extreme"].is_null()) continue;
    const double eps = g["case"]["adhesion_energy"].get<double>();
    points[g["case"]["capillary"].get<double>()].push_back(
        {eps, g["flux_ratio_extreme"]["mean"].get<double>(), g["flux_ratio_extreme"]["stderr"].get<double>()});
    if (eps > 0 && (min_positive == 0.0 || eps < min_positive)) min_positive = eps;
  }
  if (points.empty())
    throw std::invalid_argument("figure " + name + ": no group of the hematocrit fit has an interior maximum");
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
    const json* group = nullptr;
    for (const json& g : (*adhesion)["groups"])
      if (g["case"]["capillary"] == ca && g.contains("coefficients")) group = &g;
    if (group) {
      const auto& data_points = (*group)["data"];
      const double lo = data_points.front()["adhesion_energy"].get<double>();
      const double hi = data_points.back()["adhesion_energy"].get<double>();
      for (int s = 0; s <= 60; ++s) {
        const double x = lo * std::pow(hi / lo, s / 60.0), t = std::log(x);
        double y = 0, tp = 1;
        for (const auto& b : (*group)["coefficients"]) {
          y += b.get<double>() * tp;
          tp *= t;
        }
        curves << fmt::format("{:.6g} {:.6g}\n", x, y);
      }
    } else {
      curves << "nan nan\n";
    }
    curves << "\n\n";
    if (group && !(*group)["adhesion_energy_star"].is_null())
      curves << fmt::format("{:.6g} {:.6g} {:.4g}\n", (*group)["adhesion_energy_star"]["mean"].get<double>(),
                            (*group)["max_flux_ratio_extreme"]["mean"].get<double>(),
                            (*group)["adhesion_energy_star"]["stderr"].get<double>());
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
