#pragma once
// The fit of the seed's Table 1 (fit/table_one.hpp) as types; results/table_one_file.hpp reads
// and writes them.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

struct TableOneLine {
  double fibrinogen_mg_ml = 0;
  double energy_uj_m2 = 0;  ///< as printed (negative: attractive)
  double eps_bar = 0;       ///< as printed
  double fitted = 0;        ///< k |E|
  double relative_residual = 0;
  double eps_bar_per_uj_m2 = 0;
  bool off_the_line = false;
};

/// One printed eps_bar at the ratio most rows share: the row whose energy it matches, if any.
struct ExactMatch {
  double eps_bar = 0;
  std::size_t printed_in_row = 0;
  std::optional<std::size_t> energy_of_row;
  double energy_at_exact_ratio_uj_m2 = 0;
};

struct ExactReading {
  double eps_bar_per_uj_m2 = 0;
  int rows_sharing_it = 0;
  int eps_bar_matching_some_energy = 0;
  double implied_kappa_j = 0;
  std::vector<ExactMatch> eps_bar;
};

struct TableOneFit {
  std::string model;
  Estimate k_per_uj_m2;  ///< eps_bar per uJ/m^2
  double radius_um = 0;
  double implied_kappa_j = 0;
  double implied_kappa_kt_310k = 0;
  double tolerance = 0;
  std::vector<TableOneLine> rows;
  int rows_off_the_line = 0;
  ExactReading exact_reading;
};

}  // namespace rbc::results
