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

std::string figure_caption(const std::string& name) {
  static const std::map<std::string, std::string> captions{
      {"poiseuille", "The cell-free channel: simulated velocity profile against the analytic parabola."},
      {"single-cell", "One cell in shear (Ca = 1): tank-treading at lambda = 1, tumbling at lambda = 10; shapes and inclination against strain."},
      {"snapshots-lambda1", "Seed Fig. 1: membranes at phi = 0.2, Ca = 25, lambda = 1 for the adhesion energies 36.81 ... 220.91 at three times (reversible aggregation at physiological energies)."},
      {"snapshots-lambda10", "Seed Fig. 2: as Fig. 1 at lambda = 10 (aggregates that do not break up)."},
      {"snapshots-ca0.9", "Seed Fig. 6: configurations at Ca = 0.9, lambda = 1, phi = 0.1 (left) and 0.4 (right), adhesion energies 0, 5.2, 15.1, 220.91 (last snapshot)."},
      {"snapshots-ca9", "Seed Fig. 7: configurations at Ca = 9, lambda = 1, phi = 0.1 (left) and 0.4 (right), adhesion energies 0 ... 158 (last snapshot)."},
      {"streamlines", "Seed Fig. 8: streamlines in the frame moving with the cells (contours of the stream function) at Ca = 9, phi = 0.1, five adhesion energies."},
      {"flux-adhesion", "Seed Fig. 5: maximal Qc/Q0 over phi against the adhesion energy (log axis), one curve per Ca, with the fitted optimal adhesion energy (open circles, horizontal bars: its error)."},
      {"adhesion-range", "Beyond the seed (make study-adhesion-range): Fig. 5 over the seed's adhesion ladder extended, to twice and four times its largest energy at Ca = 25 and 90 and with 36.81, 73.63, 147.27 added at Ca = 0.9: maximal Qc/Q0 over phi against eps_bar, the fitted quadratic in ln eps_bar and eps_bar* (open circles)."},
      {"viscosity-capillary", "Seed Fig. 14: effective viscosity eta_eff/eta0 (left axis) and [eta] (right axis) against Ca at phi = 0.4, lambda = 1 and 10 (shear thinning). Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"schematic", "Seed Fig. 15: the simulated channel: walls, periodic length, the imposed cell-free profile and one configuration of cells."},
      {"snapshots-dense", "Seed Fig. 10: membranes at phi = 0.46, Ca = 25, lambda = 1 for four adhesion energies at three times."},
      {"flux-hematocrit", "Seed Fig. 4: cell flux Qc/Q0 against hematocrit for Ca = 0.9, 9, 25, 90 and the seed's adhesion energies, with the fitted curves and the optimal hematocrit (open circles, horizontal bars: its error). Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"flux-hematocrit-lambda10", "Seed Fig. 3: cell flux against hematocrit at lambda = 10, Ca = 25, with the fitted optima. Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"velocity-hematocrit", "Seed Fig. 11: mean cell velocity against hematocrit, four Ca panels. Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"viscosity-hematocrit", "Seed Fig. 12: normalized viscosity [eta] against hematocrit, four Ca panels. Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"viscosity-adhesion", "Seed Fig. 13: normalized viscosity [eta] against adhesion energy (log axis) at phi = 0.46, one curve per Ca, with the fitted minimum. Points: the mean over placement seeds; bars: its standard error from their spread."},
      {"tradeoff", "The speed-accuracy trade (make study-tradeoff): each knob value's change of Qc/Q0 (left) and [eta] (right) against its knob's finest run, against the CPU seconds per strain unit; lines: the run-to-run spread of single runs (other placement seeds)."},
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
