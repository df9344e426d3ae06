#include "observe/cell_sample.hpp"

#include <cmath>
#include <numbers>

#include "membrane/cell_geometry.hpp"
#include "observe/profile_average.hpp"

namespace rbc::observe {

CellSample sample_cells(const suspension::Suspension& s, const CellSample& previous) {
  const suspension::Cells& cells = s.cells();
  const std::size_t n = cells.count();
  const bool first = previous.x.size() != n;
  CellSample r;
  const std::span<const membrane::Vec2> velocities = s.node_velocities();
  for (std::size_t c = 0; c < n; ++c) {
    const auto nodes = cells.cell(c);
    const membrane::Vec2 centre = membrane::centroid(nodes);
    membrane::Vec2 v;
    for (std::size_t k = 0; k < nodes.size(); ++k) v += velocities[c * nodes.size() + k];
    v *= 1.0 / static_cast<double>(nodes.size());
    double angle = membrane::orientation(nodes).angle;
    double phase = std::atan2(nodes[0].y - centre.y, nodes[0].x - centre.x);
    if (!first) {
      angle = membrane::unwrap_axis_angle(angle, previous.angle[c]);
      const double turn = 2.0 * std::numbers::pi;
      phase += turn * std::round((previous.phase[c] - phase) / turn);
    }
    r.x.push_back(centre.x);
    r.y.push_back(centre.y);
    r.vx.push_back(v.x);
    r.vy.push_back(v.y);
    r.angle.push_back(angle);
    r.phase.push_back(phase);
  }
  const suspension::ShapeDrift drift = s.shape_drift();
  r.area_drift = drift.area;
  r.perimeter_drift = drift.perimeter;

  const fluid::Fluid& f = s.fluid();
  // Net crossings of the section x = 0: unwrapped centroids count the periodic images passed.
  const double length = f.nx();
  r.crossings = first ? 0.0 : previous.crossings;
  for (std::size_t c = 0; c < n && !first; ++c)
    r.crossings += std::floor(r.x[c] / length) - std::floor(previous.x[c] / length);
  r.concentration_profile = concentration_profile(s);
  r.clusters = find_clusters(cells.nodes(), cells.nodes_per_cell(), f.nx(), f.ny(),
                             cluster_threshold * s.coupling().pairs.sigma);
  r.breakups = first ? 0.0 : static_cast<double>(breakups(previous.clusters, r.clusters));
  return r;
}

}  // namespace rbc::observe
