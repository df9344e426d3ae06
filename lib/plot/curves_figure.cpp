// Figures of one time-averaged observable against a case parameter, with error bars: one panel
// per value of a second parameter, one curve per value of a third, and (for the flux) the
// fitted optimal-hematocrit curves with phi* marked. The seed's figures 3, 4, 11 and 12.
// Inputs: avg.json files, and optionally one fit file (rbc-fit hematocrit) for the curves.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "plot/curves_figure.hpp"
#include "run/average.hpp"

namespace rbc::plot {
namespace {

using nlohmann::json;

double case_value(const json& avg, const std::string& key) {
  if (key == "hematocrit") return avg["hematocrit"].get<double>();
  return avg["case"][key].get<double>();
}

// Case values as printed in the seed (shortest form); the achieved hematocrit to 3 digits.
std::string label(const std::string& key, double v) {
  return key == "hematocrit" ? fmt::format("{:.3g}", v) : fmt::format("{}", v);
}

std::string words(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return "'" + s + "'";
}

}  // namespace

std::map<std::string, std::string> curves_figure(const CurvesSpec& spec, const Inputs& in,
                                                 const std::string& dir) {
  if (in.data.empty() || !in.raws.empty())
    throw std::invalid_argument("figure " + spec.name + " takes avg.json files (and a fit file)");
  // panel value -> curve value -> points (x, y, err)
  std::map<double, std::map<double, std::vector<std::array<double, 3>>>> panels;
  const json* fit = nullptr;
  for (std::size_t i = 0; i < in.data.size(); ++i) {
    const json& d = in.data[i];
    if (d.contains("fit")) {
      if (d["fit"] != "optimal_hematocrit" || fit)
        throw std::invalid_argument(in.origins[i] + ": figure " + spec.name +
                                    " takes at most one optimal_hematocrit fit");
      fit = &d;
      continue;
    }
    run::check_average(d, in.origins[i]);
    const json& y = d[spec.y];
    if (y.is_null()) continue;  // e.g. the cell-free case has no flux ratio
    panels[case_value(d, spec.panel)][case_value(d, spec.curve)].push_back(
        {case_value(d, spec.x), y["mean"].get<double>(), y["stderr"].get<double>()});
  }
  if (panels.empty()) throw std::invalid_argument("figure " + spec.name + ": no data with " + spec.y);
  const std::string data_path = dir + "/" + spec.name + ".dat";
  const std::string fit_path = dir + "/" + spec.name + "-fit.dat";
  std::ofstream data(data_path), curves(fit_path);
  data << fmt::format("# {} {} stderr: one block per (panel {}, curve {})\n", spec.x, spec.y,
                      spec.panel, spec.curve);
  curves << "# fitted curve (x, y), and phi* (x, y) in a second block, per (panel, curve)\n";
  std::vector<std::string> panel_labels, counts, offsets, curve_labels;
  int block = 0;
  for (auto& [p, by_curve] : panels) {
    panel_labels.push_back(label(spec.panel, p));
    offsets.push_back(std::to_string(block));
    counts.push_back(std::to_string(by_curve.size()));
    for (auto& [c, points] : by_curve) {
      std::sort(points.begin(), points.end());
      curve_labels.push_back(label(spec.curve, c));
      for (const auto& [x, y, e] : points) data << fmt::format("{:.8g} {:.8g} {:.4g}\n", x, y, e);
      data << "\n\n";
      // The fitted curve of this group, if the fit has it with an interior optimum or not.
      bool drawn = false;
      if (fit)
        for (const json& g : (*fit)["groups"]) {
          if (g["case"][spec.panel] != p || g["case"][spec.curve] != c || !g.contains("coefficients")) continue;
          const double lo = points.front()[0], hi = points.back()[0];
          const auto& k = g["coefficients"];
          for (int s = 0; s <= 60; ++s) {
            const double x = lo + (hi - lo) * s / 60.0;
            double y = 0, xp = x;
            for (const auto& a : k) {  // powers 1, 2, (3): phi (a0 + a1 phi + a2 phi^2)
              y += a.get<double>() * xp;
              xp *= x;
            }
            curves << fmt::format("{:.6g} {:.6g}\n", x, y);
          }
          curves << "\n\n";
          if (!g["phi_star"].is_null())
            curves << fmt::format("{:.6g} {:.6g} {:.4g}\n", g["phi_star"]["mean"].get<double>(),
                                  g["flux_ratio_extreme"]["mean"].get<double>(),
                                  g["phi_star"]["stderr"].get<double>());
          else
            curves << "nan nan nan\n";
          curves << "\n\n";
          drawn = true;
          break;
        }
      if (!drawn) curves << "nan nan\n\n\nnan nan nan\n\n\n";
      ++block;
    }
  }
  if (!data || !curves) throw std::runtime_error(data_path + ": cannot write");
  return {{"table", "'" + data_path + "'"},
          {"fit_table", "'" + fit_path + "'"},
          {"with_fit", fit ? "1" : "0"},
          {"panels", std::to_string(panels.size())},
          {"panel_labels", words(panel_labels)},
          {"curve_counts", words(counts)},
          {"curve_offsets", words(offsets)},
          {"curve_labels", words(curve_labels)}};
}

}  // namespace rbc::plot
