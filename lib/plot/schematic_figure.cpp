// Figure "schematic" (the seed's Fig. 15, its sketch of the simulation): the periodic channel
// between its walls with one configuration of cells (the last snapshot of a run) and the
// imposed cell-free velocity profile u(y) = 4 u_m y (W - y) / W^2 drawn as arrows.
#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "io/run_files.hpp"
#include "plot/figure.hpp"
#include "plot/membranes_table.hpp"

namespace rbc::plot {

std::map<std::string, std::string> schematic_figure(const Inputs& in, const std::string& dir) {
  if (in.raws.size() != 1 || !in.no_tables())
    throw std::invalid_argument("figure schematic takes one raw.h5 file");
  const io::RawSeries raw = io::read_raw(in.raws.front());
  if (raw.cells() < 1 || raw.header.scene.flow.kind != "channel" || raw.snapshot_strain.empty())
    throw std::invalid_argument(in.raws.front() + ": figure schematic needs membrane snapshots in the channel");
  const std::string table = dir + "/schematic.dat";
  std::ofstream out(table);
  write_membranes(raw, raw.snapshot_strain.size() - 1, out);
  if (!out) throw std::runtime_error(table + ": cannot write");
  const units::LatticeParameters& p = raw.header.parameters;
  const units::Scene& s = raw.header.scene;
  return {{"table", "'" + table + "'"},
          {"aspect", fmt::format("{:.6g}", static_cast<double>(p.nx) / p.ny)},
          {"width_um", fmt::format("{:.6g}", s.channel.width_um)},
          {"radius_um", fmt::format("{:.6g}", s.cells.radius_um)},
          {"label", fmt::format("'{} cells, {{/Symbol f}} = {:.3g}, Ca = {}, ε̄ = {}'", p.cells,
                                p.hematocrit, s.flow.capillary, s.adhesion.energy)}};
}

}  // namespace rbc::plot
