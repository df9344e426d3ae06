#pragma once
// The seed's Table 1 (fibrinogen level -> adhesion energy between two RBCs measured by AFM,
// Brust et al. 2014 -> the dimensionless eps_bar it uses). By its definition
// eps_bar = eps_adh R0^2 / kappa is proportional to the adhesion energy at fixed R0 and kappa:
// a least-squares fit of eps_bar = k |E| through the origin (the table gives no errors, so
// unweighted) gives k, the implied bending modulus kappa = R0^2 / k, and each row's residual;
// rows off the single linear mapping by more than `tolerance` (relative) are flagged.
// The exact reading: the ratio eps_bar / |E| that most rows share to 1e-3 (the seed's 22.5 per
// uJ/m^2, kappa = 4.0e-19 J at R0 = 3 um), and for every printed eps_bar the row, if any, whose
// energy it matches at that ratio -- so a column shifted against the energies shows as eps_bar
// values that match another row's energy.
#include <span>

#include "results/table_one.hpp"

namespace rbc::fit {

struct TableOneRow {
  double fibrinogen_mg_ml;
  double energy_uj_m2;  ///< adhesion energy, as printed (negative: attractive)
  double eps_bar;
};

/// radius_um: the R0 the seed's mapping used (its W = 22.5 um with W/R0 = 7.5: 3 um).
results::TableOneFit table_one_fit(std::span<const TableOneRow> rows, double radius_um, double tolerance);

}  // namespace rbc::fit
