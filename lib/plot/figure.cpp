#include "plot/figure.hpp"

#include "plot/curves_figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> poiseuille_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> single_cell_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> snapshots_dense_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> concentration_figure(const Inputs&, const std::string&);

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
      // Fig. 13: against eps_bar at one phi, curves by Ca.
      {"viscosity-adhesion",
       curves({"viscosity-adhesion", "adhesion_energy", "normalized_viscosity", "hematocrit", "capillary"})},
      {"concentration-dense", &concentration_figure},
  };
  return makers;
}
}  // namespace

FigureMaker figure_maker(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

std::string figure_caption(const std::string& name) {
  static const std::map<std::string, std::string> captions{
      {"poiseuille", "The cell-free channel: simulated velocity profile against the analytic parabola."},
      {"single-cell", "One cell in shear (Ca = 1): tank-treading at lambda = 1, tumbling at lambda = 10; shapes and inclination against strain."},
      {"snapshots-dense", "Seed Fig. 10: membranes at phi = 0.46, Ca = 25, lambda = 1 for four adhesion energies at three times."},
      {"flux-hematocrit", "Seed Fig. 4: cell flux Qc/Q0 against hematocrit for Ca = 0.9, 9, 25, 90 and the seed's adhesion energies, with the fitted curves and the optimal hematocrit (open circles, horizontal bars: its error)."},
      {"flux-hematocrit-lambda10", "Seed Fig. 3: cell flux against hematocrit at lambda = 10, Ca = 25, with the fitted optima."},
      {"velocity-hematocrit", "Seed Fig. 11: mean cell velocity against hematocrit, four Ca panels."},
      {"viscosity-hematocrit", "Seed Fig. 12: normalized viscosity [eta] against hematocrit, four Ca panels."},
      {"viscosity-adhesion", "Seed Fig. 13: normalized viscosity [eta] against adhesion energy at phi = 0.46, one curve per Ca."},
      {"concentration-dense", "Seed Fig. 9: time-averaged concentration across the channel at phi = 0.46, Ca = 25, four adhesion energies (bands: one standard error)."},
  };
  const auto it = captions.find(name);
  return it == captions.end() ? name : it->second;
}

std::vector<std::string> figure_names() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : registry()) names.push_back(name);
  return names;
}

}  // namespace rbc::plot
