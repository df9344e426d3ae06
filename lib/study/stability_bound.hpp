#pragma once
// The explicit immersed-boundary coupling holds only while the membrane's springs are soft
// against the fluid's viscosity: k_l / nu0 below a bound measured per profile (docs/accuracy.md,
// "Choosing the profiles"). k_l / nu0 grows as Re nu0 (units/lattice_parameters.hpp), so a case
// whose springs are stiffer than the bound allows runs at a lower Reynolds number. A profile says
//     [stability]  max_spring_ratio = X
// and every case of every study it expands gets Re lowered (never raised) to the largest value,
// to two significant digits, at which k_l / nu0 <= X; the lowered Re is the case's own (its
// scene and directory name say it).
//
// The springs' force scale max(1, Ca, eps_bar / 40) (units/lattice_parameters.hpp) lets adhesion
// strain a membrane as far as eps_bar / max(1, Ca) = 40 before the springs stiffen with it, and
// there paper's perimeters drift 1-1.8 % and areas 0.2 % (docs/accuracy.md, "Where the targets
// break"). A profile that says
//     [stability]  adhesion_stiffness_ratio = R   (R < 40)
// stiffens the springs (numerics.stretching and numerics.area, by one factor) of every case where
// eps_bar / R exceeds max(1, Ca) to the scale max(1, Ca, eps_bar / R), the factor rounded up to
// two significant digits; the case's Re then falls with its k_l / nu0. A study that sets
// numerics.stretching or numerics.area itself measures its springs, and keeps them.
#include "units/scene.hpp"

namespace rbc::study {

struct StabilityBound {
  double max_spring_ratio = 0;          ///< 0: no bound
  double adhesion_stiffness_ratio = 0;  ///< 0: the engine's units::adhesion_stiffness_ratio
};

/// The scene with both springs stiffened to the force scale max(1, Ca, eps_bar / ratio) where it
/// exceeds the engine's max(1, Ca, eps_bar / 40); ratio 0: the scene as it is.
units::Scene with_adhesion_springs(units::Scene scene, double ratio);

/// The scene with flow.reynolds lowered until k_l / nu0 <= bound.max_spring_ratio.
units::Scene within_stability(units::Scene scene, const StabilityBound& bound);

/// k_l / nu0 of a scene (units::derive).
double spring_ratio(const units::Scene& scene);

}  // namespace rbc::study
