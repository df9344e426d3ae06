#pragma once
// Boundaries as ghost fills: after a collide-stream the ghost layer of the freshly written buffer
// is set so that the next pull reads
//   - across x = 0 / x = nx: the periodic image (always);
//   - across y: either the periodic image, or the half-way bounce-back of the population that
//     left the same node towards the wall, with the moving-wall correction
//       f_d(x, t+1) = f*_{opp(d)}(x, t) + 2 w_d rho_w (c_d . u_w) / cs^2        (rho_w = 1)
//     (Ladd, J. Fluid Mech. 271, 1994; Krueger et al. 2017, sec. 5.3.3).
#include "fluid/fluid_config.hpp"
#include "fluid/populations.hpp"

namespace rbc::fluid {

void fill_ghosts(Populations& f, const FluidConfig& config);

}  // namespace rbc::fluid
