#include "suspension/suspension.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "membrane/cell_geometry.hpp"

namespace rbc::suspension {

using membrane::Vec2;

Suspension::Suspension(const fluid::FluidConfig& fluid, Cells cells, const CouplingConfig& coupling)
    : fluid_(fluid),
      cells_(std::move(cells)),
      coupling_(coupling),
      lattice_{fluid.nx, fluid.ny},
      forces_(cells_.nodes().size()),
      velocities_(cells_.nodes().size()),
      stencils_(cells_.nodes().size()) {
  if (fluid.cross == fluid::CrossBoundary::walls)
    walls_ = contact::WallRepulsion{static_cast<double>(fluid.ny), ibm::support(coupling.kernel),
                                    coupling.wall_strength};
  if (cells_.count() == 0) return;  // the cell-free channel: the plain fluid step
  fluid_.force_x();                  // the coupled step always runs with a force field
  if (coupling.tau_in != fluid.tau) {
    interior_.emplace(lattice_, coupling.tau_in, fluid.tau);
    mark_interior();
  }
}

void Suspension::compute_forces() {
  std::fill(forces_.begin(), forces_.end(), Vec2{});
  const std::size_t n = cells_.nodes_per_cell();
  for (std::size_t c = 0; c < cells_.count(); ++c)
    membrane::add_membrane_forces(coupling_.membrane, cells_.cell(c),
                                  std::span<Vec2>(forces_).subspan(c * n, n));
  if (walls_) {
    const auto nodes = cells_.nodes();
    for (std::size_t k = 0; k < nodes.size(); ++k) forces_[k] += walls_->force(nodes[k]);
  }
}

void Suspension::mark_interior() {
  if (interior_) interior_->update(cells_.spans(), fluid_.tau());
}

std::span<const std::size_t> Suspension::interior() const {
  return interior_ ? interior_->inside() : std::span<const std::size_t>{};
}

void Suspension::step() {
  if (cells_.count() == 0) {
    fluid_.step();
    return;
  }
  compute_forces();

  const std::span<double> fx = fluid_.force_x();
  const std::span<double> fy = fluid_.force_y();
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  const std::span<Vec2> nodes = cells_.nodes();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    stencils_[k] = ibm::make_stencil(coupling_.kernel, nodes[k], lattice_);
    ibm::spread(stencils_[k], forces_[k], {fx.data(), fy.data()});
  }

  fluid_.step();

  const ibm::ConstFieldRef u{fluid_.velocity_x().data(), fluid_.velocity_y().data()};
  const double width = fluid_.ny();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec2 v = ibm::interpolate(stencils_[k], u);
    velocities_[k] = v;
    nodes[k] += v;
    const double moved = membrane::norm(v);
    if (!(moved <= max_node_step))
      throw StepFailure(fmt::format(
          "cell {} node {} moved {:.3g} lattice units in one step (limit {}) near ({:.4g}, "
          "{:.4g}): forces too strong for the fluid to follow (raise the resolution)",
          k / cells_.nodes_per_cell(), k % cells_.nodes_per_cell(), moved, max_node_step,
          nodes[k].x, nodes[k].y));
    if (walls_ && !(nodes[k].y > 0.0 && nodes[k].y < width))
      throw StepFailure(fmt::format(
          "cell {} node {} crossed the wall y = {} (now at y = {:.4g}): wall repulsion too weak "
          "for this flow",
          k / cells_.nodes_per_cell(), k % cells_.nodes_per_cell(), nodes[k].y < width / 2 ? 0.0 : width,
          nodes[k].y));
  }

  mark_interior();
}

ShapeDrift Suspension::shape_drift() const {
  ShapeDrift d;
  const membrane::MembraneModel& m = coupling_.membrane;
  const double rest_perimeter = m.rest_length * static_cast<double>(cells_.nodes_per_cell());
  for (std::size_t c = 0; c < cells_.count(); ++c) {
    const double a = std::abs(membrane::area(cells_.cell(c)) - m.rest_area) / m.rest_area;
    const double p =
        std::abs(membrane::perimeter(cells_.cell(c)) - rest_perimeter) / rest_perimeter;
    if (a > d.area) d = {a, d.perimeter, c, d.worst_perimeter_cell};
    if (p > d.perimeter) d = {d.area, p, d.worst_area_cell, c};
  }
  return d;
}

}  // namespace rbc::suspension
