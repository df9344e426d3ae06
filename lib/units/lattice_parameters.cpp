#include "units/lattice_parameters.hpp"

#include <fmt/format.h>

#include "units/flat_adhesion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rbc::units {
namespace {

constexpr double cs = 0.57735026918962576451;  // 1/sqrt(3)

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

std::int64_t steps_for(double strain, double steps_per_strain, const char* what) {
  const double n = std::round(strain * steps_per_strain);
  if (!(n < 1e15)) fail(fmt::format("{} is {:.3g} steps: too many to run", what, n));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

}  // namespace

LatticeParameters derive(const Scene& s) {
  validate(s);
  LatticeParameters p;
  const double confinement = s.channel.width_um / s.cells.radius_um;  // W / R0
  const double rows = std::round(s.numerics.radius_lattice * confinement);
  if (rows < 3 || rows > 1e5)
    fail(fmt::format("channel width of {} lattice nodes is out of range [3, 1e5]", rows));
  p.ny = static_cast<int>(rows);
  const double columns = std::round(s.channel.length * rows);
  if (columns < 1 || columns > 1e6)
    fail(fmt::format("channel length of {} lattice nodes is out of range [1, 1e6]", columns));
  p.nx = static_cast<int>(columns);
  p.radius = rows / confinement;

  p.tau_out = s.numerics.tau_out;
  p.tau_in = 0.5 + s.cells.viscosity_contrast * (p.tau_out - 0.5);
  if (!(p.tau_out > 0.5) || !(p.tau_in > 0.5))
    fail(fmt::format("relaxation times must exceed 1/2 (tau_out = {}, tau_in = {})", p.tau_out,
                     p.tau_in));
  p.viscosity = (p.tau_out - 0.5) / 3.0;
  p.max_velocity = s.flow.reynolds * p.viscosity / rows;
  p.mach = p.max_velocity / cs;
  if (p.mach > max_mach)
    fail(fmt::format("Mach number u_m/cs = {:.3g} exceeds {} (lower flow.reynolds or raise "
                     "numerics.tau_out)",
                     p.mach, max_mach));
  p.mean_velocity = 2.0 * p.max_velocity / 3.0;
  // Channel: the body force of Poiseuille flow with maximum u_m. Shear: walls at -+u_m give
  // the same mean shear rate 2 u_m / W.
  const bool shear = s.flow.kind == "shear";
  p.force = shear ? 0.0 : 8.0 * p.viscosity * p.max_velocity / (rows * rows);
  p.wall_speed = shear ? p.max_velocity : 0.0;
  p.shear_rate = 2.0 * p.max_velocity / rows;
  p.bending_modulus = p.viscosity * p.shear_rate * std::pow(p.radius, 3) / s.flow.capillary;

  const double cell_area = std::numbers::pi * p.radius * p.radius;
  const double channel_area = static_cast<double>(p.nx) * rows;
  if (s.cells.count) {
    p.cells = *s.cells.count;
  } else if (s.cells.hematocrit > 0) {
    p.cells = static_cast<std::int64_t>(std::round(s.cells.hematocrit * channel_area / cell_area));
    if (p.cells == 0)
      fail(fmt::format("hematocrit {} places no cell in this channel (one cell is phi = {:.3g})",
                       s.cells.hematocrit, cell_area / channel_area));
  }
  p.hematocrit = static_cast<double>(p.cells) * cell_area / channel_area;
  if (p.hematocrit >= 1) fail(fmt::format("{} cells cannot fit: phi would be {:.3g}", p.cells,
                                          p.hematocrit));

  p.perimeter = 2.0 * std::numbers::pi * p.radius / std::sqrt(s.cells.reduced_area);
  p.nodes_per_cell = std::max(8, static_cast<int>(std::round(p.perimeter / s.numerics.node_spacing)));
  p.node_spacing = p.perimeter / p.nodes_per_cell;
  p.bending_constant = 4.0 * p.bending_modulus / p.node_spacing;
  const double scale =
      membrane_force_scale(p.bending_modulus, p.radius, s.flow.capillary, s.adhesion.energy);
  p.stretching_constant = s.numerics.stretching * scale;
  p.area_constant = s.numerics.area * scale;
  p.cell_area = cell_area;
  p.wall_repulsion = wall_repulsion_strain * p.stretching_constant / p.node_spacing;
  p.adhesion_density = s.adhesion.energy * p.bending_modulus / (p.radius * p.radius);
  p.sigma = s.adhesion.sigma * p.node_spacing;
  p.cutoff = s.adhesion.cutoff * p.sigma;
  const FlatAdhesion flat = flat_adhesion(1.0 / s.adhesion.sigma, s.adhesion.cutoff);
  p.adhesion_constant = flat.constant;
  p.adhesion_distance = flat.distance * p.sigma;
  p.lj_epsilon = p.adhesion_density * p.node_spacing * p.node_spacing / (flat.constant * p.sigma);

  // Contact core force at 0.8 sigma: eps_c (12/r)[(sigma/r)^12 - (sigma/r)^6] = 161.1 eps_c/sigma.
  p.contact_epsilon = p.wall_repulsion * p.sigma * 0.8 /
                      (12.0 * (std::pow(1.25, 12) - std::pow(1.25, 6)));
  p.steps_per_strain = 1.0 / p.shear_rate;
  p.steps = steps_for(s.run.strain, p.steps_per_strain, "run.strain");
  p.output_interval = steps_for(s.run.output_every, p.steps_per_strain, "run.output_every");
  p.snapshot_interval = steps_for(s.run.snapshot_every, p.steps_per_strain, "run.snapshot_every");
  p.field_interval = s.run.field_every > 0
                         ? steps_for(s.run.field_every, p.steps_per_strain, "run.field_every")
                         : 0;
  return p;
}

std::vector<std::pair<std::string, double>> named_values(const LatticeParameters& p) {
  const auto d = [](auto v) { return static_cast<double>(v); };
  return {{"nx", d(p.nx)},
          {"ny", d(p.ny)},
          {"radius", p.radius},
          {"tau_out", p.tau_out},
          {"tau_in", p.tau_in},
          {"viscosity", p.viscosity},
          {"max_velocity", p.max_velocity},
          {"mean_velocity", p.mean_velocity},
          {"mach", p.mach},
          {"force", p.force},
          {"shear_rate", p.shear_rate},
          {"bending_modulus", p.bending_modulus},
          {"cells", d(p.cells)},
          {"hematocrit", p.hematocrit},
          {"perimeter", p.perimeter},
          {"nodes_per_cell", d(p.nodes_per_cell)},
          {"node_spacing", p.node_spacing},
          {"bending_constant", p.bending_constant},
          {"stretching_constant", p.stretching_constant},
          {"area_constant", p.area_constant},
          {"cell_area", p.cell_area},
          {"wall_repulsion", p.wall_repulsion},
          {"wall_speed", p.wall_speed},
          {"adhesion_density", p.adhesion_density},
          {"sigma", p.sigma},
          {"cutoff", p.cutoff},
          {"adhesion_constant", p.adhesion_constant},
          {"adhesion_distance", p.adhesion_distance},
          {"lj_epsilon", p.lj_epsilon},
          {"contact_epsilon", p.contact_epsilon},
          {"steps_per_strain", p.steps_per_strain},
          {"steps", d(p.steps)},
          {"output_interval", d(p.output_interval)},
          {"snapshot_interval", d(p.snapshot_interval)},
          {"field_interval", d(p.field_interval)}};
}

}  // namespace rbc::units
