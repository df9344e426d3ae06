#pragma once
// A figure: the tables behind it, written from avg.json/fit files (or, for figures of shapes
// and time series, raw.h5 files), and the gnuplot variables its script figures/<name>.gp reads.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "results/average.hpp"
#include "results/optimum_fit.hpp"
#include "results/tradeoff.hpp"

namespace rbc::plot {

struct Inputs {
  std::vector<results::Average> averages;    ///< the avg.json files, in command-line order
  std::vector<std::string> average_origins;  ///< their paths
  std::vector<results::OptimumFit> optima;   ///< fits of the optima (rbc-fit hematocrit, ...)
  std::vector<std::string> optimum_origins;  ///< their paths
  std::vector<results::Tradeoff> tradeoffs;  ///< rbc-fit tradeoff files
  std::vector<std::string> raws;             ///< raw.h5 files, in command-line order
  bool no_tables() const { return averages.empty() && optima.empty() && tradeoffs.empty(); }
};

/// Writes the figure's tables into `table_dir`; returns gnuplot variables (name -> value text).
using FigureMaker =
    std::function<std::map<std::string, std::string>(const Inputs&, const std::string& table_dir)>;

/// The maker of a figure by name, or nullptr.
FigureMaker figure_maker(const std::string& name);
/// Names of every figure rbc-plot can make.
std::vector<std::string> figure_names();

}  // namespace rbc::plot
