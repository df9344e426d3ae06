// Figure "streamlines" (the seed's Fig. 8): streamlines in the frame moving with the cells,
// drawn as contours of the stream function of the last field snapshot of each run, with the
// membranes of that instant; one panel per adhesion energy (ascending).
// The frame moves at the cells' mean velocity U at that instant (observe/stream_function.hpp).
// Closed contours between cells are the recirculations the seed's argument turns on.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/run_files.hpp"
#include "observe/stream_function.hpp"
#include "plot/figure.hpp"
#include "plot/membranes_table.hpp"

namespace rbc::plot {

std::map<std::string, std::string> streamlines_figure(const Inputs& in, const std::string& dir) {
  if (in.raws.empty() || !in.no_tables())
    throw std::invalid_argument("figure streamlines takes raw.h5 files (one per adhesion energy)");
  std::vector<io::RawSeries> runs;
  for (const auto& path : in.raws) {
    runs.push_back(io::read_raw(path));
    if (runs.back().cells() < 1 || runs.back().header.scene.flow.kind != "channel")
      throw std::invalid_argument(path + ": figure streamlines needs cells in the channel");
    if (runs.back().field_strain.empty())
      throw std::invalid_argument(path + ": raw.h5 has no field snapshots (set run.field_every)");
  }
  std::sort(runs.begin(), runs.end(), [](const io::RawSeries& a, const io::RawSeries& b) {
    return a.header.scene.adhesion.energy < b.header.scene.adhesion.energy;
  });
  const std::string psi_path = dir + "/streamlines-psi.dat", cells_path = dir + "/streamlines-cells.dat";
  std::ofstream psi(psi_path), cells(cells_path);
  psi << "# x/W, y/W, psi / (U W) in the cells' frame: one block per run, scans at fixed x\n";
  cells << "# membranes at the field snapshot: one block per run\n";
  std::map<std::string, std::string> vars;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const io::RawSeries& raw = runs[r];
    const int nx = raw.header.parameters.nx, ny = raw.header.parameters.ny;
    const std::size_t s = raw.field_strain.size() - 1;
    const observe::FieldSnapshot f = raw.fields(s);
    const double u = observe::cells_velocity(f), width = ny;
    if (!(u > 0)) throw std::invalid_argument(in.raws[r] + ": the cells do not move downstream");
    const std::vector<double> stream = observe::stream_function(f, u);
    for (int x = 0; x < nx; ++x) {
      for (int y = 0; y <= ny; ++y)
        psi << fmt::format("{:.5f} {:.5f} {:.6g}\n", x / width, y / width,
                           stream[static_cast<std::size_t>(x * (ny + 1) + y)] / (u * width));
      psi << "\n";
    }
    psi << "\n";
    // The membrane snapshot of the same instant (field and membrane snapshots share steps at
    // the end of a run; otherwise the nearest).
    std::size_t m = 0;
    for (std::size_t k = 1; k < raw.snapshot_strain.size(); ++k)
      if (std::abs(raw.snapshot_strain[k] - raw.field_strain[s]) <
          std::abs(raw.snapshot_strain[m] - raw.field_strain[s]))
        m = k;
    write_membranes(raw, m, cells);
    vars[fmt::format("title_{}", r + 1)] =
        fmt::format("'ε̄ = {:.6g}, strain {:.3g}, U = {:.3g} u_m'", raw.header.scene.adhesion.energy,
                    raw.field_strain[s], u / raw.header.parameters.max_velocity);
  }
  if (!psi || !cells) throw std::runtime_error(psi_path + ": cannot write");
  const units::LatticeParameters& p = runs.front().header.parameters;
  vars["psi_table"] = "'" + psi_path + "'";
  vars["cells_table"] = "'" + cells_path + "'";
  vars["contour_stem"] = "'" + dir + "/streamlines-contour'";
  vars["rows"] = std::to_string(runs.size());
  vars["aspect"] = fmt::format("{:.6g}", static_cast<double>(p.nx) / p.ny);
  vars["label"] = fmt::format("'Ca = {}, {{/Symbol l}} = {}, {{/Symbol f}} = {:.3g}, R_0 = {:.3g}'",
                              runs.front().header.scene.flow.capillary,
                              runs.front().header.scene.cells.viscosity_contrast, p.hematocrit, p.radius);
  return vars;
}

}  // namespace rbc::plot
