#pragma once
// The speed-accuracy trade (issue 7, `make study-tradeoff`): runs of study/tradeoff.toml vary one
// numerical knob at a time around a centre setting, for a few physical cases. For each case
// (Ca, lambda, eps_bar) and knob the runs that differ from the centre in that knob only are
// compared with the run at the knob's finest value:
//   radius_lattice  largest is finest     reynolds  smallest (closest to Stokes flow)
//   length          largest (L/W)         kernel    peskin4
//   collision       trt                   tau_out   smallest (tau_in = 1/2 + lambda (tau_out - 1/2))
//   strain          largest (run length)
// giving the relative change of Qc/Q0 and [eta] (with combined standard errors), the relative
// L2 difference of the concentration profiles, the CPU seconds per strain unit and the run's
// stability (quality). Runs with other placement seeds are replicas: their spread (sample sd of
// Qc/Q0 and [eta]) is the run-to-run variation of single runs, at the centre and at any knob
// value run with several seeds. The knobs' series stay at the centre's seed; the paired summary
// pools every seed whose own series reaches the finest value, over all cases, per knob value.
#include <string>
#include <vector>

#include "results/average.hpp"
#include "results/tradeoff.hpp"

namespace rbc::fit {

/// The knobs' series per case, the replicas' spread and the paired summary (results/tradeoff.hpp).
results::Tradeoff tradeoff(const std::vector<results::Average>& averages);

}  // namespace rbc::fit
