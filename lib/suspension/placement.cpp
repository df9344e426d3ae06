#include "suspension/placement.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "membrane/cell_shape.hpp"

namespace rbc::suspension {

std::vector<membrane::Vec2> initial_cells(const units::Scene& scene,
                                          const units::LatticeParameters& p) {
  if (p.cells == 0) return {};
  if (p.cells > 1)
    throw std::invalid_argument(fmt::format(
        "{} cells: this build places a single cell only (set cells.count = 1)", p.cells));
  return membrane::reduced_area_cell(scene.cells.reduced_area, p.radius, p.nodes_per_cell,
                                     {0.5 * p.nx, 0.5 * p.ny}, 0.0);
}

}  // namespace rbc::suspension
