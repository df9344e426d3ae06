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
#include "results/average_file.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/pool.hpp"

namespace rbc::plot {
namespace {

// Case values as printed in the seed (shortest form); the achieved hematocrit to 3 digits.
std::string label(const std::string& key, double v) {
  return key == "hematocrit" ? fmt::format("{:.3g}", v) : fmt::format("{}", v);
}

// Whether fit group g is the one of (panel p, curve c): matched on the curve key and, where the
// group names it, the panel key (a hematocrit to 0.01: fits record the achieved phi rounded).
bool fitted_group(const results::FitGroup& g, const CurvesSpec& spec, double p, double c) {
  const std::optional<double> gc = results::parameter(g.key, spec.curve), gp = results::parameter(g.key, spec.panel);
  if (g.coefficients.empty() || gc != c) return false;
  if (!gp) return true;
  return spec.panel == "hematocrit" ? std::abs(*gp - p) < 0.01 : *gp == p;
}

double first_positive(const std::vector<std::array<double, 3>>& sorted) {
  for (const auto& point : sorted)
    if (point[0] > 0) return point[0];
  return 0.0;
}

std::string words(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return "'" + s + "'";
}

}  // namespace

std::map<std::string, std::string> curves_figure(const CurvesSpec& spec, const Inputs& in,
                                                 const std::string& dir) {
  if (in.averages.empty() || !in.raws.empty())
    throw std::invalid_argument("figure " + spec.name + " takes avg.json files (and a fit file)");
  // panel value -> curve value -> points (x, y, err)
  std::map<double, std::map<double, std::vector<std::array<double, 3>>>> panels;
  const results::OptimumFit* fit = nullptr;
  if (!in.tradeoffs.empty()) throw std::invalid_argument("figure " + spec.name + " takes no tradeoff fit");
  for (std::size_t i = 0; i < in.optima.size(); ++i) {
    const results::OptimumFit& d = in.optima[i];
    if (d.kind == results::OptimumKind::optimal_adhesion || fit)
      throw std::invalid_argument(in.optimum_origins[i] + ": figure " + spec.name +
                                  " takes at most one fit, optimal_hematocrit or minimal_viscosity");
    fit = &d;
  }
  // One point per parameter set: replicas (other placement seeds) pooled, as in the fits.
  for (const results::Average& d : results::pool_replicas(in.averages)) {
    const std::optional<results::Estimate>& y = results::estimate_named(d, spec.y);
    if (!y) continue;  // e.g. the cell-free case has no flux ratio
    panels[results::parameter(d, spec.panel)][results::parameter(d, spec.curve)].push_back(
        {results::parameter(d, spec.x), y->mean, y->stderr_});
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
        for (const results::FitGroup& g : fit->groups) {
          if (!fitted_group(g, spec, p, c)) continue;
          const bool in_phi = fit->kind == results::OptimumKind::optimal_hematocrit;
          // phi (a0 + a1 phi + ...) over the data, or b0 + b1 ln x + ... over its eps_bar > 0.
          double lo = points.front()[0], hi = points.back()[0];
          if (!in_phi) lo = first_positive(points);
          if (!(lo > 0) && !in_phi) continue;
          for (int s = 0; s <= 60; ++s) {
            const double x = in_phi ? lo + (hi - lo) * s / 60.0 : lo * std::pow(hi / lo, s / 60.0);
            const double t = in_phi ? x : std::log(x);
            double y = 0, tp = in_phi ? t : 1.0;
            for (const double a : g.coefficients) {
              y += a * tp;
              tp *= t;
            }
            curves << fmt::format("{:.6g} {:.6g}\n", x, y);
          }
          curves << "\n\n";
          if (g.star && g.extreme)
            curves << fmt::format("{:.6g} {:.6g} {:.4g}\n", g.star->mean, g.extreme->mean, g.star->stderr_);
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
  double min_positive = 0.0, hematocrit_sum = 0.0;
  bool zero_x = false;
  for (const results::Average& d : in.averages) {
    const double x = results::parameter(d, spec.x);
    zero_x = zero_x || x <= 0;
    if (x > 0 && (min_positive == 0.0 || x < min_positive)) min_positive = x;
    hematocrit_sum += d.hematocrit;
  }
  const double mean_hematocrit = hematocrit_sum / static_cast<double>(in.averages.size());
  return {{"table", "'" + data_path + "'"},
          {"min_positive_x", fmt::format("{:.6g}", min_positive)},
          {"has_zero_x", zero_x ? "1" : "0"},
          {"mean_hematocrit", fmt::format("{:.6g}", mean_hematocrit)},
          {"fit_table", "'" + fit_path + "'"},
          {"with_fit", fit ? "1" : "0"},
          {"panels", std::to_string(panels.size())},
          {"panel_labels", words(panel_labels)},
          {"curve_counts", words(counts)},
          {"curve_offsets", words(offsets)},
          {"curve_labels", words(curve_labels)}};
}

}  // namespace rbc::plot
