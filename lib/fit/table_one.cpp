#include "fit/table_one.hpp"

#include <cmath>
#include <stdexcept>

namespace rbc::fit {

results::TableOneFit table_one_fit(std::span<const TableOneRow> rows, double radius_um, double tolerance) {
  if (rows.size() < 2) throw std::invalid_argument("table 1 fit needs two rows or more");
  double se = 0, ee = 0;
  for (const TableOneRow& r : rows) {
    se += std::abs(r.energy_uj_m2) * r.eps_bar;
    ee += r.energy_uj_m2 * r.energy_uj_m2;
  }
  const double k = se / ee;  // eps_bar per uJ/m^2
  double ss = 0;
  for (const TableOneRow& r : rows) ss += std::pow(r.eps_bar - k * std::abs(r.energy_uj_m2), 2);
  const double k_err = std::sqrt(ss / static_cast<double>(rows.size() - 1) / ee);
  // kappa = eps_adh R0^2 / eps_bar = R0^2 / k, in J (uJ/m^2 x um^2 = 1e-18 J).
  const double kappa = radius_um * radius_um / k * 1e-18;
  const double kT = 1.380649e-23 * 310.0;
  results::TableOneFit out;
  out.model = "eps_bar = k |E_adh| (through the origin, unweighted)";
  out.k_per_uj_m2 = {k, k_err, std::nullopt};
  out.radius_um = radius_um;
  out.implied_kappa_j = kappa;
  out.implied_kappa_kt_310k = kappa / kT;
  out.tolerance = tolerance;
  int flagged = 0;
  for (const TableOneRow& r : rows) {
    const double predicted = k * std::abs(r.energy_uj_m2);
    const double relative = (r.eps_bar - predicted) / predicted;
    const bool off = std::abs(relative) > tolerance;
    flagged += off;
    out.rows.push_back({r.fibrinogen_mg_ml, r.energy_uj_m2, r.eps_bar, predicted, relative,
                        r.eps_bar / std::abs(r.energy_uj_m2), off});
  }
  out.rows_off_the_line = flagged;

  // The exact reading: the ratio most rows share, and where each eps_bar lands on it.
  constexpr double same = 1e-3;
  double exact = NAN;
  int sharing = 0;
  for (const TableOneRow& a : rows) {
    const double ratio = a.eps_bar / std::abs(a.energy_uj_m2);
    int n = 0;
    for (const TableOneRow& b : rows) n += std::abs(b.eps_bar / std::abs(b.energy_uj_m2) / ratio - 1) < same;
    if (n > sharing) sharing = n, exact = ratio;
  }
  results::ExactReading& reading = out.exact_reading;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::optional<std::size_t> row;
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (std::abs(exact * std::abs(rows[j].energy_uj_m2) / rows[i].eps_bar - 1) < same) row = j;
    reading.eps_bar_matching_some_energy += row.has_value();
    reading.eps_bar.push_back({rows[i].eps_bar, i, row, rows[i].eps_bar / exact});
  }
  reading.eps_bar_per_uj_m2 = exact;
  reading.rows_sharing_it = sharing;
  reading.implied_kappa_j = radius_um * radius_um / exact * 1e-18;
  return out;
}

}  // namespace rbc::fit
