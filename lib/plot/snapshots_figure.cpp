// Snapshot figures (plot/snapshots_figure.hpp); membranes coloured by cell.
#include "plot/snapshots_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/figure_extract.hpp"
#include "io/run_files.hpp"
#include "plot/membranes_table.hpp"

namespace rbc::plot {

std::map<std::string, std::string> snapshots_figure(const SnapshotsSpec& spec, const Inputs& in,
                                                    const std::string& dir) {
  const bool by_time = spec.columns == SnapshotsSpec::Columns::times;
  if (in.raws.empty() || !in.no_tables())
    throw std::invalid_argument("figure " + spec.name + " takes raw.h5 files (one per case)");
  std::vector<io::RawSeries> runs;
  for (const auto& path : in.raws) {
    runs.push_back(io::read_raw(path));
    if (runs.back().cells() < 1 || runs.back().header.scene.flow.kind != "channel")
      throw std::invalid_argument(path + ": figure " + spec.name + " needs cells in the channel");
    if (runs.back().snapshot_strain.empty())
      throw std::invalid_argument(path + ": raw.h5 has no membrane snapshots");
  }
  // Rows by eps_bar, then (columns by hematocrit) phi within a row.
  std::sort(runs.begin(), runs.end(), [](const io::RawSeries& a, const io::RawSeries& b) {
    return std::pair(a.header.scene.adhesion.energy, a.header.parameters.hematocrit) <
           std::pair(b.header.scene.adhesion.energy, b.header.parameters.hematocrit);
  });
  std::vector<double> energies, hematocrits;
  for (const io::RawSeries& raw : runs) {
    const double e = raw.header.scene.adhesion.energy, h = raw.header.scene.cells.hematocrit;
    if (std::find(energies.begin(), energies.end(), e) == energies.end()) energies.push_back(e);
    if (std::find(hematocrits.begin(), hematocrits.end(), h) == hematocrits.end()) hematocrits.push_back(h);
  }
  std::sort(hematocrits.begin(), hematocrits.end());
  if (by_time && hematocrits.size() > 1)
    throw std::invalid_argument("figure " + spec.name + " shows one hematocrit; the runs have several");
  if (!by_time && runs.size() != energies.size() * hematocrits.size())
    throw std::invalid_argument("figure " + spec.name + " needs one run per (eps_bar, phi)");

  const std::string table = dir + "/" + spec.name + ".dat";
  std::ofstream out(table);
  out << "# x/W, y/W, cell: one block per panel, rows by ascending eps_bar\n";
  std::size_t columns = by_time ? io::most_drawn_times : hematocrits.size();
  if (by_time)
    for (const io::RawSeries& raw : runs) columns = std::min(columns, raw.snapshot_strain.size());
  std::map<std::string, std::string> vars;
  std::size_t panel = 0;
  for (const io::RawSeries& raw : runs) {
    const std::vector<std::size_t> picks =
        by_time ? io::drawn_snapshots(raw.snapshot_strain, columns)
                : std::vector<std::size_t>{raw.snapshot_strain.size() - 1};
    for (const std::size_t s : picks) {
      write_membranes(raw, s, out);
      vars[fmt::format("title_{}", ++panel)] = fmt::format(
          "'ε̄ = {:.6g}, {}'", raw.header.scene.adhesion.energy,
          by_time ? fmt::format("strain {:.3g}", raw.snapshot_strain[s])
                  : fmt::format("{{/Symbol f}} = {:.3g}, strain {:.3g}", raw.header.parameters.hematocrit,
                                raw.snapshot_strain[s]));
    }
  }
  if (!out) throw std::runtime_error(table + ": cannot write");
  const io::RawSeries& first = runs.front();
  const units::LatticeParameters& p = first.header.parameters;
  vars["table"] = "'" + table + "'";
  vars["rows"] = std::to_string(energies.size());
  vars["columns"] = std::to_string(columns);
  vars["aspect"] = fmt::format("{:.6g}", static_cast<double>(p.nx) / p.ny);
  vars["label"] = fmt::format(
      "'{}Ca = {}, {{/Symbol l}} = {}, R_0 = {:.3g}, W/R_0 = {:.3g}'",
      by_time ? fmt::format("{} cells, {{/Symbol f}} = {:.3g}, ", p.cells, p.hematocrit) : "",
      first.header.scene.flow.capillary, first.header.scene.cells.viscosity_contrast, p.radius,
      p.ny / p.radius);
  return vars;
}

}  // namespace rbc::plot
