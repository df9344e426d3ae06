#include "plot/figure.hpp"

#include "plot/curves_figure.hpp"
#include "plot/snapshots_figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> poiseuille_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> single_cell_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> concentration_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> flux_adhesion_figure(const std::string& name, const Inputs&, const std::string&);
std::map<std::string, std::string> streamlines_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> schematic_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> tradeoff_figure(const Inputs&, const std::string&);

namespace {
FigureMaker curves(CurvesSpec spec) {
  return [spec](const Inputs& in, const std::string& dir) { return curves_figure(spec, in, dir); };
}
FigureMaker snapshots(const std::string& name, SnapshotsSpec::Columns columns) {
  const SnapshotsSpec spec{name, columns};
  return [spec](const Inputs& in, const std::string& dir) { return snapshots_figure(spec, in, dir); };
}
FigureMaker flux_adhesion(const std::string& name) {
  return [name](const Inputs& in, const std::string& dir) { return flux_adhesion_figure(name, in, dir); };
}
constexpr auto by_time = SnapshotsSpec::Columns::times;
constexpr auto by_hematocrit = SnapshotsSpec::Columns::hematocrits;

const std::map<std::string, FigureMaker>& registry() {
  static const std::map<std::string, FigureMaker> makers{
      {"poiseuille", &poiseuille_figure},
      {"single-cell", &single_cell_figure},
      // The seed's figures 1, 2, 10 (three times) and 6, 7 (two hematocrits).
      {"snapshots-lambda1", snapshots("snapshots-lambda1", by_time)},
      {"snapshots-lambda10", snapshots("snapshots-lambda10", by_time)},
      {"snapshots-dense", snapshots("snapshots-dense", by_time)},
      {"snapshots-ca0.9", snapshots("snapshots-ca0.9", by_hematocrit)},
      {"snapshots-ca9", snapshots("snapshots-ca9", by_hematocrit)},
      {"flux-adhesion", flux_adhesion("flux-adhesion")},
      // Beyond the seed (make study-adhesion-range): Fig. 5 over the extended adhesion ladder.
      {"adhesion-range", flux_adhesion("adhesion-range")},
      {"streamlines", &streamlines_figure},
      {"schematic", &schematic_figure},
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
      // Fig. 14: against Ca at one phi, panels by lambda.
      {"viscosity-capillary",
       curves({"viscosity-capillary", "capillary", "relative_viscosity", "viscosity_contrast", "adhesion_energy"})},
      {"concentration-dense", &concentration_figure},
      // Issue 7's speed-accuracy trade (make study-tradeoff), from rbc-fit tradeoff.
      {"tradeoff", &tradeoff_figure},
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
