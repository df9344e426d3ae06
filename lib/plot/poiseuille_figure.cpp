// Figure "poiseuille": the simulated cell-free velocity profile against the analytic one,
// with the relative L2 error.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "plot/figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> poiseuille_figure(const Inputs& in, const std::string& dir) {
  if (in.averages.size() != 1 || !in.optima.empty() || !in.tradeoffs.empty() || !in.raws.empty())
    throw std::invalid_argument("figure poiseuille takes exactly one avg.json");
  const results::Average& avg = in.averages.front();
  if (avg.cells != 0)
    throw std::invalid_argument(in.average_origins.front() + ": figure poiseuille needs a cell-free case");
  const results::Profile& profile = avg.velocity_profile;
  const std::string table = dir + "/poiseuille.dat";
  std::ofstream out(table);
  out << "# y/W  u_x/u_m (simulated)  stderr  4 y/W (1 - y/W) (analytic)\n";
  double e2 = 0.0;
  double n2 = 0.0;
  for (std::size_t j = 0; j < profile.y.size(); ++j) {
    const double y = profile.y[j];
    const double u = profile.value[j];
    const double exact = 4.0 * y * (1.0 - y);
    e2 += (u - exact) * (u - exact);
    n2 += exact * exact;
    out << fmt::format("{:.8f} {:.12e} {:.3e} {:.12e}\n", y, u, profile.stderr_[j],
                       exact);
  }
  if (!out) throw std::runtime_error(table + ": cannot write");
  const results::Case& c = avg.case_;
  return {{"table", "'" + table + "'"},
          {"l2_error", fmt::format("'{:.2e}'", std::sqrt(e2 / n2))},
          {"label", fmt::format("'W = {}, {}, {:.3g} strain, Re = {}'", c.width, c.collision, avg.strain, c.reynolds)}};
}

}  // namespace rbc::plot
