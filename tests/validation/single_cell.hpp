#pragma once
// One cell in a scene's flow, run through the library exactly as rbc-simulate runs it
// (units::derive, suspension::channel_config / coupling_config / start_flow), started at a
// chosen place, and tracked: the observables the single-cell validations assert on.
#include <cmath>
#include <vector>

#include "membrane/cell_geometry.hpp"
#include "membrane/cell_shape.hpp"
#include "observe/cell_sample.hpp"
#include "suspension/channel.hpp"
#include "units/lattice_parameters.hpp"

namespace rbc::validation {

struct Track {
  std::vector<double> strain, angle, phase, x, y, vx, area_drift, perimeter_drift, bending, energy;
  double largest_area_drift = 0;       ///< over every step, not only the samples
  double largest_perimeter_drift = 0;
  units::LatticeParameters parameters;

  /// Index of the first sample at or after strain t.
  std::size_t at(double t) const {
    std::size_t i = 0;
    while (i + 1 < strain.size() && strain[i] < t) ++i;
    return i;
  }
};

/// A scene for one cell in shear between walls moving at -+u_m, W/R0 = 8, L/W = 1.5,
/// particle Reynolds number gamma_dot R0^2 / nu0 = Re / 32 = 0.1.
inline units::Scene shear_scene(double radius_lattice, double capillary, double lambda) {
  units::Scene s;
  s.channel.width_um = 24.0;
  s.channel.length = 1.5;
  s.cells.radius_um = 3.0;
  s.cells.count = 1;
  s.cells.viscosity_contrast = lambda;
  s.flow.kind = "shear";
  s.flow.capillary = capillary;
  s.flow.reynolds = 3.2;
  s.numerics.radius_lattice = radius_lattice;
  return s;
}

/// Runs the scene's single cell from centroid (fx L, fy W), long axis along x, for `strain`
/// strain units, sampling every `every`.
/// With `at_rest` the walls stand still and the fluid starts at rest: time is still counted in
/// the scene's strain units, which are also units of the membrane relaxation time
/// eta0 R0^3 / kappa = Ca / <gamma_dot>.
inline Track run_single_cell(const units::Scene& scene, double fx, double fy, double strain,
                             double every, bool at_rest = false) {
  Track t;
  const units::LatticeParameters p = units::derive(scene);
  t.parameters = p;
  fluid::FluidConfig flow = suspension::channel_config(scene, p);
  if (at_rest) flow.wall_speed_bottom = flow.wall_speed_top = flow.force_x = 0.0;
  suspension::Suspension s(
      flow,
      suspension::Cells(p.nodes_per_cell,
                        membrane::reduced_area_cell(scene.cells.reduced_area, p.radius,
                                                    p.nodes_per_cell, {fx * p.nx, fy * p.ny}, 0.0)),
      suspension::coupling_config(scene, p));
  if (!at_rest) suspension::start_flow(s.fluid(), scene, p);
  const auto steps = static_cast<long>(std::round(strain * p.steps_per_strain));
  const auto interval = std::max(1L, static_cast<long>(std::round(every * p.steps_per_strain)));
  observe::CellSample previous;
  for (long step = 0; step <= steps; ++step) {
    if (step > 0) s.step();
    const suspension::ShapeDrift d = s.shape_drift();
    t.largest_area_drift = std::max(t.largest_area_drift, d.area);
    t.largest_perimeter_drift = std::max(t.largest_perimeter_drift, d.perimeter);
    if (step % interval != 0) continue;
    previous = observe::sample_cells(s, previous);
    t.strain.push_back(static_cast<double>(step) / p.steps_per_strain);
    t.angle.push_back(previous.angle[0]);
    t.phase.push_back(previous.phase[0]);
    t.x.push_back(previous.x[0]);
    t.y.push_back(previous.y[0]);
    t.vx.push_back(previous.vx[0]);
    t.area_drift.push_back(previous.area_drift);
    t.perimeter_drift.push_back(previous.perimeter_drift);
    const membrane::MembraneEnergy e = membrane::membrane_energy(s.coupling().membrane, s.cells().cell(0));
    t.bending.push_back(e.bending);
    t.energy.push_back(e.total());
  }
  return t;
}

}  // namespace rbc::validation
