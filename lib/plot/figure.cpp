#include "plot/figure.hpp"

#include "plot/curves_figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> poiseuille_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> single_cell_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> snapshots_dense_figure(const Inputs&, const std::string&);

namespace {
FigureMaker curves(CurvesSpec spec) {
  return [spec](const Inputs& in, const std::string& dir) { return curves_figure(spec, in, dir); };
}

const std::map<std::string, FigureMaker>& registry() {
  static const std::map<std::string, FigureMaker> makers{
      {"poiseuille", &poiseuille_figure},
      {"single-cell", &single_cell_figure},
      {"snapshots-dense", &snapshots_dense_figure},
      // The seed's figures 4, 3, 11, 12: against phi, panels by Ca, curves by eps_bar.
      {"flux-hematocrit", curves({"flux-hematocrit", "hematocrit", "flux_ratio", "capillary", "adhesion_energy"})},
      {"flux-hematocrit-lambda10",
       curves({"flux-hematocrit-lambda10", "hematocrit", "flux_ratio", "capillary", "adhesion_energy"})},
      {"velocity-hematocrit",
       curves({"velocity-hematocrit", "hematocrit", "cell_velocity", "capillary", "adhesion_energy"})},
      {"viscosity-hematocrit",
       curves({"viscosity-hematocrit", "hematocrit", "normalized_viscosity", "capillary", "adhesion_energy"})},
  };
  return makers;
}
}  // namespace

FigureMaker figure_maker(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

std::vector<std::string> figure_names() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : registry()) names.push_back(name);
  return names;
}

}  // namespace rbc::plot
