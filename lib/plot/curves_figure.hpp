#pragma once
// A family of figures: an avg.json observable ({"mean", "stderr"}) against a case parameter,
// panels and curves by two more (plot/curves_figure.cpp).
#include <map>
#include <string>

#include "plot/figure.hpp"

namespace rbc::plot {

struct CurvesSpec {
  std::string name;   ///< figure name (and figures/<name>.gp)
  std::string x;      ///< "hematocrit" or a "case" field
  std::string y;      ///< an avg.json estimate: flux_ratio, cell_velocity, normalized_viscosity, ...
  std::string panel;  ///< a "case" field, one panel per value
  std::string curve;  ///< a "case" field, one curve per value
};

std::map<std::string, std::string> curves_figure(const CurvesSpec& spec, const Inputs& in,
                                                 const std::string& dir);

}  // namespace rbc::plot
