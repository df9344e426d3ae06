// Figure "snapshots-dense": membranes of a dense suspension in the channel, coloured by cell,
// one row per adhesion energy (ascending) and one column per time: the snapshots nearest to
// one third, two thirds and the end of each run. x is wrapped into [0, L): a cell across the
// periodic edge is drawn at both images (gnuplot clips each at the border).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/run_files.hpp"
#include "membrane/cell_geometry.hpp"
#include "plot/figure.hpp"

namespace rbc::plot {
namespace {

constexpr std::size_t max_times = 3;

// The snapshots nearest to strains T/n, 2T/n, ..., T (T the last), made distinct when the
// snapshots are few: n = min(3, snapshots).
std::vector<std::size_t> chosen(const std::vector<double>& strain, std::size_t n) {
  std::vector<std::size_t> picks;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = strain.back() * static_cast<double>(k + 1) / static_cast<double>(n);
    std::size_t best = 0;
    for (std::size_t s = 1; s < strain.size(); ++s)
      if (std::abs(strain[s] - t) < std::abs(strain[best] - t)) best = s;
    picks.push_back(k > 0 ? std::max(best, picks.back() + 1) : best);
  }
  for (std::size_t k = n; k-- > 0;)  // pushed past the end: pull back, keeping them distinct
    picks[k] = std::min(picks[k], strain.size() - n + k);
  return picks;
}

// One gnuplot data block per (run, time): columns x/W, y/W, cell; cells separated by blank
// lines, blocks by two.
void write_membranes(const io::RawSeries& raw, std::size_t s, std::ofstream& out) {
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

}  // namespace

std::map<std::string, std::string> snapshots_dense_figure(const Inputs& in, const std::string& dir) {
  if (in.raws.empty() || !in.data.empty())
    throw std::invalid_argument("figure snapshots-dense takes raw.h5 files (one per adhesion energy)");
  std::vector<io::RawSeries> runs;
  for (const auto& path : in.raws) {
    runs.push_back(io::read_raw(path));
    if (runs.back().cells() < 2 || runs.back().header.scene.flow.kind != "channel")
      throw std::invalid_argument(path + ": figure snapshots-dense needs a suspension in the channel");
    if (runs.back().snapshot_strain.empty())
      throw std::invalid_argument(path + ": raw.h5 has no membrane snapshots");
  }
  std::sort(runs.begin(), runs.end(), [](const io::RawSeries& a, const io::RawSeries& b) {
    return a.header.scene.adhesion.energy < b.header.scene.adhesion.energy;
  });
  const std::string table = dir + "/snapshots-dense.dat";
  std::ofstream out(table);
  out << "# x/W, y/W, cell: one block per (run, time), runs by ascending eps_bar\n";
  std::map<std::string, std::string> vars;
  std::size_t times = max_times;
  for (const io::RawSeries& raw : runs) times = std::min(times, raw.snapshot_strain.size());
  std::string rows, strains;
  for (const io::RawSeries& raw : runs) {
    for (const std::size_t s : chosen(raw.snapshot_strain, times)) {
      write_membranes(raw, s, out);
      strains += fmt::format("{}{:.3g}", strains.empty() ? "" : " ", raw.snapshot_strain[s]);
    }
    rows += fmt::format("{}{:.6g}", rows.empty() ? "" : " ", raw.header.scene.adhesion.energy);
  }
  if (!out) throw std::runtime_error(table + ": cannot write");
  const io::RawSeries& first = runs.front();
  const units::LatticeParameters& p = first.header.parameters;
  vars["table"] = "'" + table + "'";
  vars["runs"] = std::to_string(runs.size());
  vars["times"] = std::to_string(times);
  vars["energies"] = "'" + rows + "'";
  vars["strains"] = "'" + strains + "'";
  vars["aspect"] = fmt::format("{:.6g}", static_cast<double>(p.nx) / p.ny);
  vars["label"] = fmt::format("'{} cells, phi = {:.3g}, Ca = {}, lambda = {}, R0 = {:.3g}, W/R0 = {:.3g}'",
                              p.cells, p.hematocrit, first.header.scene.flow.capillary,
                              first.header.scene.cells.viscosity_contrast, p.radius, p.ny / p.radius);
  return vars;
}

}  // namespace rbc::plot
