#pragma once
// The seed's fitted optima (docs/design.md, "fits"), from avg.json files or from other fits.
// Each result is a results::OptimumFit (results/optimum_fit.hpp): one group per set of runs
// that differ only in the fitted variable.
//
//   optimal_hematocrit  per (Ca, eps_bar, lambda, numerics): Qc/Q0 = phi (a0 + a1 phi [+ a2
//                       phi^2]) weighted by the flux errors. The form is exact at phi -> 0 (no
//                       cells, no cell flux) and makes <v_c>/ubar0 a low-order polynomial in
//                       phi; the quadratic term only with 5 points or more (2 degrees of
//                       freedom left). phi* and max Qc/Q0 by the delta method; beside them
//                       where the data peak (fit/data_extreme.hpp).
//   optimal_adhesion    per (Ca, lambda, numerics), from an optimal_hematocrit fit: the maximal
//                       Qc/Q0 where the data peak, of groups whose highest point is inside the
//                       phi range, against x = ln eps_bar (eps_bar > 0), quadratic in x;
//                       eps_bar* = exp(x*). Not the cubic's maxima: Q_c/Q_0 can peak more
//                       sharply than the cubic follows, and its maximum then lies below the data.
// Every group records where its data put the extreme too (on the fitted axis, x or ln x).
//   minimal_viscosity   per (Ca, lambda, phi, numerics), from avg.json files: [eta] against
//                       ln eps_bar, quadratic; the eps_bar of minimal [eta].
// The eps_bar fits group over the channel Reynolds number too: Re is a numerical parameter
// (docs/design.md), lowered where strong adhesion stiffens the membrane (study/flux-hematocrit).
// A curve whose extreme lies at an end of its range is reported with the shape "rising" or
// "falling" and no optimum. Runs that differ only in the placement seed are pooled into one
// point first (results/pool.hpp); each group's data then lists the pooled points.
#include <vector>

#include "results/average.hpp"
#include "results/optimum_fit.hpp"

namespace rbc::fit {

// `pending`: the runs a study declares that have not finished (make verdicts), as their case and
// achieved hematocrit (run::case_of). A group some of whose values of the fitted variable only
// they would give is left out and listed in `incomplete`, as is a group of the hematocrit fit
// whose data stop short of the fit's phi range (a run stopped on a guard); the adhesion fit
// leaves out a (Ca, lambda) one of whose adhesive hematocrit groups was left out.
results::OptimumFit optimal_hematocrit(const std::vector<results::Average>& averages,
                                       const std::vector<results::Average>& pending = {});
results::OptimumFit optimal_adhesion(const results::OptimumFit& hematocrit_fit);
results::OptimumFit minimal_viscosity(const std::vector<results::Average>& averages,
                                      const std::vector<results::Average>& pending = {});

}  // namespace rbc::fit
