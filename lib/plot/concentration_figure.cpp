// Figure "concentration-dense" (the seed's Fig. 9): the time-averaged fraction of each lattice
// row inside cells against y/W, one curve per adhesion energy (ascending), with its standard
// error; from the avg.json files of a dense study at one (phi, Ca). Replicas (runs of one point
// with other placement seeds) are pooled row by row into one curve, so the band includes the
// run-to-run spread (results/pool.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "plot/figure.hpp"
#include "results/pool.hpp"

namespace rbc::plot {

std::map<std::string, std::string> concentration_figure(const Inputs& in, const std::string& dir) {
  if (in.averages.empty() || !in.optima.empty() || !in.tradeoffs.empty() || !in.raws.empty())
    throw std::invalid_argument("figure concentration-dense takes avg.json files");
  for (std::size_t i = 0; i < in.averages.size(); ++i)
    if (in.averages[i].cells == 0)
      throw std::invalid_argument(in.average_origins[i] + ": figure concentration-dense needs cells");
  std::vector<results::Average> runs = results::pool_replicas(in.averages);
  std::sort(runs.begin(), runs.end(), [](const results::Average& a, const results::Average& b) {
    return a.case_.adhesion_energy < b.case_.adhesion_energy;
  });
  const std::string table = dir + "/concentration-dense.dat";
  std::ofstream out(table);
  out << "# y/W, fraction inside cells, stderr: one block per point (replicas pooled), eps_bar ascending\n";
  std::string labels;
  for (const results::Average& r : runs) {
    const results::Profile& c = r.concentration_profile;
    for (std::size_t j = 0; j < c.y.size(); ++j)
      out << fmt::format("{:.6f} {:.6g} {:.3g}\n", c.y[j], c.value[j], c.stderr_[j]);
    out << "\n\n";
    labels += fmt::format("{}{}", labels.empty() ? "" : " ", r.case_.adhesion_energy);
  }
  if (!out) throw std::runtime_error(table + ": cannot write");
  const results::Case& c = runs.front().case_;
  return {{"table", "'" + table + "'"},
          {"runs", std::to_string(runs.size())},
          {"energies", "'" + labels + "'"},
          {"label", fmt::format("'phi = {:.3g}, Ca = {}, lambda = {}'", runs.front().hematocrit, c.capillary,
                                c.viscosity_contrast)}};
}

}  // namespace rbc::plot
