// Figure "single-cell": one cell in shear, lambda = 1 beside lambda = 10. Membrane outlines at
// several snapshot times (centred on the centroid, in units of R0, laid out left to right) and
// the inclination of the long axis against strain: constant while tank-treading, falling by pi
// per half-turn while tumbling.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "io/run_files.hpp"
#include "membrane/cell_geometry.hpp"
#include "plot/figure.hpp"

namespace rbc::plot {
namespace {

constexpr std::size_t max_panels = 6;  // snapshot times drawn per contrast
constexpr double panel_spacing = 3.5;  // in R0: a cell of reduced area 0.65 is ~3 R0 long

// Evenly spread snapshot indices, each at most once.
std::vector<std::size_t> chosen(std::size_t snapshots) {
  std::vector<std::size_t> s;
  const std::size_t panels = std::min(max_panels, snapshots);
  for (std::size_t k = 0; k < panels; ++k)
    s.push_back(panels == 1 ? 0 : (snapshots - 1) * k / (panels - 1));
  return s;
}

void write_shapes(const io::RawSeries& raw, const std::string& path) {
  const units::LatticeParameters& p = raw.header.parameters;
  const auto n = static_cast<std::size_t>(p.nodes_per_cell);
  const std::size_t snapshots = raw.snapshot_strain.size();
  if (snapshots == 0) throw std::invalid_argument("raw.h5 has no membrane snapshots");
  std::ofstream out(path);
  out << fmt::format("# (x - x_c)/R0 + {} k, (y - y_c)/R0, node-0 flag, for snapshot panel k\n",
                     panel_spacing);
  const std::vector<std::size_t> picks = chosen(snapshots);
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const std::size_t s = picks[k];
    std::vector<membrane::Vec2> cell(n);
    for (std::size_t i = 0; i < n; ++i)
      cell[i] = {raw.snapshot_nodes[s * 2 * n + 2 * i], raw.snapshot_nodes[s * 2 * n + 2 * i + 1]};
    const membrane::Vec2 c = membrane::centroid(cell);
    out << fmt::format("# strain {:.3f}\n", raw.snapshot_strain[s]);
    for (std::size_t i = 0; i <= n; ++i) {
      const membrane::Vec2 r = cell[i % n];
      // Node 0 is marked in a third column so the plot shows the membrane circulating.
      out << fmt::format("{:.5f} {:.5f} {}\n",
                         (r.x - c.x) / p.radius + panel_spacing * static_cast<double>(k),
                         (r.y - c.y) / p.radius, i == 0 ? 1 : 0);
    }
    out << "\n\n";
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

std::string snapshot_labels(const io::RawSeries& raw) {
  std::string labels;
  for (const std::size_t s : chosen(raw.snapshot_strain.size()))
    labels += fmt::format("{}{:.3g}", labels.empty() ? "" : ", ", raw.snapshot_strain[s]);
  return "'" + labels + "'";
}

}  // namespace

std::map<std::string, std::string> single_cell_figure(const Inputs& in, const std::string& dir) {
  if (in.raws.size() != 2 || !in.no_tables())
    throw std::invalid_argument("figure single-cell takes two raw.h5 files (lambda = 1 and 10)");
  std::vector<io::RawSeries> runs;
  for (const auto& path : in.raws) {
    runs.push_back(io::read_raw(path));
    const units::Scene& s = runs.back().header.scene;
    if (s.flow.kind != "shear" || runs.back().cells() != 1)
      throw std::invalid_argument(path + ": figure single-cell needs one cell in shear flow");
  }
  std::sort(runs.begin(), runs.end(), [](const io::RawSeries& a, const io::RawSeries& b) {
    return a.header.scene.cells.viscosity_contrast < b.header.scene.cells.viscosity_contrast;
  });
  std::map<std::string, std::string> vars;
  const std::string angle_table = dir + "/single-cell-angle.dat";
  std::ofstream angle(angle_table);
  angle << "# strain, inclination/pi (unwrapped): one block per run, low contrast first\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string shapes = dir + fmt::format("/single-cell-shapes-{}.dat", r);
    write_shapes(runs[r], shapes);
    const std::string tag = r == 0 ? "low" : "high";
    vars["shapes_" + tag] = "'" + shapes + "'";
    vars["times_" + tag] = snapshot_labels(runs[r]);
    vars["lambda_" + tag] = fmt::format("'{}'", runs[r].header.scene.cells.viscosity_contrast);
    for (std::size_t i = 0; i < runs[r].rows(); ++i)
      angle << fmt::format("{:.5f} {:.6f}\n", runs[r].strain[i],
                           runs[r].cell_angle[i] / std::numbers::pi);
    angle << "\n\n";
  }
  if (!angle) throw std::runtime_error(angle_table + ": cannot write");
  const units::LatticeParameters& p = runs[0].header.parameters;
  vars["angle_table"] = "'" + angle_table + "'";
  vars["label"] = fmt::format("'Ca = {}, R0 = {:.3g}, W/R0 = {:.3g}, {}'",
                              runs[0].header.scene.flow.capillary, p.radius, p.ny / p.radius,
                              runs[0].header.scene.numerics.collision);
  return vars;
}

}  // namespace rbc::plot
