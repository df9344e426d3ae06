#pragma once
// The explicit immersed-boundary coupling holds only while the membrane's springs are soft
// against the fluid's viscosity: k_l / nu0 below a bound measured per profile (docs/accuracy.md,
// "Choosing the profiles"). k_l / nu0 grows as Re nu0 (units/lattice_parameters.hpp), so a case
// whose springs are stiffer than the bound allows runs at a lower Reynolds number. A profile says
//     [stability]  max_spring_ratio = X
// and every case of every study it expands gets Re lowered (never raised) to the largest value,
// to two significant digits, at which k_l / nu0 <= X; the lowered Re is the case's own (its
// scene and directory name say it).
#include "units/scene.hpp"

namespace rbc::study {

struct StabilityBound {
  double max_spring_ratio = 0;  ///< 0: no bound
};

/// The scene with flow.reynolds lowered until k_l / nu0 <= bound.max_spring_ratio.
units::Scene within_stability(units::Scene scene, const StabilityBound& bound);

/// k_l / nu0 of a scene (units::derive).
double spring_ratio(const units::Scene& scene);

}  // namespace rbc::study
