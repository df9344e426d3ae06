// The figures' tables (lib/plot): what rbc-plot hands to gnuplot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "average_fixture.hpp"
#include "plot/figure.hpp"

namespace rbc::plot {
namespace {

using nlohmann::json;

// An average at phi = 0.46 with a two-row concentration profile.
results::Average average(double eps, int seed, std::vector<double> phi) {
  return testing::average({{"case", {{"capillary", 25.0}, {"adhesion_energy", eps}, {"seed", seed}}},
                           {"hematocrit", 0.46},
                           {"cells", 33},
                           {"concentration_profile", {{"y", {0.25, 0.75}}, {"phi", phi}, {"stderr", {0.01, 0.01}}}}});
}

Inputs averages_in(std::vector<results::Average> averages, std::vector<std::string> origins) {
  Inputs in;
  in.averages = std::move(averages);
  in.average_origins = std::move(origins);
  return in;
}

// Fig. 9 from a replicated study: the two seeds of eps_bar = 0 become one curve (the mean row by
// row, the band their pooled error: here their spread, sqrt(0.02 / 2) = 0.1, not the runs' own
// 0.01), beside the single run of eps_bar = 36.81; energies ascending.
TEST(ConcentrationFigure, PoolsReplicasRowByRow) {
  const auto dir = std::filesystem::temp_directory_path() / "rbc_concentration_figure";
  std::filesystem::create_directories(dir);
  const FigureMaker make = figure_maker("concentration-dense");
  ASSERT_TRUE(make);
  const auto vars = make(averages_in({average(36.81, 1, {0.2, 0.2}), average(0.0, 1, {0.1, 0.3}), average(0.0, 2, {0.3, 0.5})},
                                     {"a.json", "b.json", "c.json"}),
                         dir.string());
  EXPECT_EQ(vars.at("runs"), "2");
  EXPECT_EQ(vars.at("energies"), "'0 36.81'");
  std::ifstream table(dir / "concentration-dense.dat");
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::vector<double> row(3);
    in >> row[0] >> row[1] >> row[2];
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NEAR(rows[0][1], 0.2, 1e-12);
  EXPECT_NEAR(rows[1][1], 0.4, 1e-12);
  EXPECT_NEAR(rows[0][2], 0.1, 1e-6);
  EXPECT_NEAR(rows[2][1], 0.2, 1e-12);
  EXPECT_NEAR(rows[2][2], 0.01, 1e-9);
  // The same seed twice is one run given twice, not two replicas.
  EXPECT_THROW(make(averages_in({average(0.0, 1, {0.1, 0.3}), average(0.0, 1, {0.1, 0.3})}, {"a.json", "b.json"}),
                    dir.string()),
               std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rbc::plot
