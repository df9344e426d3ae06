// Figure "concentration-dense" (the seed's Fig. 9): the time-averaged fraction of each lattice
// row inside cells against y/W, one curve per adhesion energy (ascending), with its standard
// error; from the avg.json files of a dense study at one (phi, Ca). Replicas (runs of one point
// with other placement seeds) are pooled row by row into one curve, so the band includes the
// run-to-run spread (analysis/replicas.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "analysis/replicas.hpp"
#include "plot/figure.hpp"
#include "run/average.hpp"

namespace rbc::plot {

std::map<std::string, std::string> concentration_figure(const Inputs& in, const std::string& dir) {
  if (in.data.empty() || !in.raws.empty())
    throw std::invalid_argument("figure concentration-dense takes avg.json files");
  for (std::size_t i = 0; i < in.data.size(); ++i) {
    run::check_average(in.data[i], in.origins[i]);
    if (in.data[i]["cells"].get<long>() == 0)
      throw std::invalid_argument(in.origins[i] + ": figure concentration-dense needs cells");
  }
  const std::vector<nlohmann::json> points = analysis::pool_replicas(in.data);
  std::vector<const nlohmann::json*> runs;
  for (const nlohmann::json& p : points) runs.push_back(&p);
  std::sort(runs.begin(), runs.end(), [](const nlohmann::json* a, const nlohmann::json* b) {
    return (*a)["case"]["adhesion_energy"].get<double>() < (*b)["case"]["adhesion_energy"].get<double>();
  });
  const std::string table = dir + "/concentration-dense.dat";
  std::ofstream out(table);
  out << "# y/W, fraction inside cells, stderr: one block per point (replicas pooled), eps_bar ascending\n";
  std::string labels;
  for (const auto* r : runs) {
    const auto& c = (*r)["concentration_profile"];
    for (std::size_t j = 0; j < c["y"].size(); ++j)
      out << fmt::format("{:.6f} {:.6g} {:.3g}\n", c["y"][j].get<double>(), c["phi"][j].get<double>(),
                         c["stderr"][j].get<double>());
    out << "\n\n";
    labels += fmt::format("{}{}", labels.empty() ? "" : " ", (*r)["case"]["adhesion_energy"].get<double>());
  }
  if (!out) throw std::runtime_error(table + ": cannot write");
  const auto& c = (*runs.front())["case"];
  return {{"table", "'" + table + "'"},
          {"runs", std::to_string(runs.size())},
          {"energies", "'" + labels + "'"},
          {"label", fmt::format("'phi = {:.3g}, Ca = {}, lambda = {}'", (*runs.front())["hematocrit"].get<double>(),
                                c["capillary"].get<double>(), c["viscosity_contrast"].get<double>())}};
}

}  // namespace rbc::plot
