#include "plot/membranes_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "membrane/cell_geometry.hpp"

namespace rbc::plot {

void write_membranes(const io::RawSeries& raw, std::size_t s, std::ostream& out) {
  const units::LatticeParameters& p = raw.header.parameters;
  const auto n = static_cast<std::size_t>(p.nodes_per_cell);
  const double length = p.nx, width = p.ny;
  const double* row = raw.snapshot_nodes.data() + s * 2 * n * raw.cells();
  out << fmt::format("# strain {:.3f}\n", raw.snapshot_strain[s]);
  for (std::size_t c = 0; c < raw.cells(); ++c) {
    std::vector<membrane::Vec2> cell(n);
    for (std::size_t i = 0; i < n; ++i) cell[i] = {row[2 * (c * n + i)], row[2 * (c * n + i) + 1]};
    const double shift = length * std::floor(membrane::centroid(cell).x / length);
    double left = 1e300, right = -1e300;
    for (const membrane::Vec2& r : cell) {
      left = std::min(left, r.x - shift);
      right = std::max(right, r.x - shift);
    }
    std::vector<double> images{0.0};
    if (right > length) images.push_back(-length);
    if (left < 0) images.push_back(length);
    for (const double image : images) {
      for (std::size_t i = 0; i <= n; ++i)
        out << fmt::format("{:.5f} {:.5f} {}\n", (cell[i % n].x - shift + image) / width,
                           cell[i % n].y / width, c);
      out << "\n";
    }
  }
  out << "\n";
}

}  // namespace rbc::plot
