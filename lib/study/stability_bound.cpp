#include "study/stability_bound.hpp"

#include <cmath>

#include "units/lattice_parameters.hpp"

namespace rbc::study {

double spring_ratio(const units::Scene& scene) {
  const units::LatticeParameters p = units::derive(scene);
  return p.stretching_constant / p.viscosity;
}

units::Scene within_stability(units::Scene scene, const StabilityBound& bound) {
  if (bound.max_spring_ratio <= 0) return scene;
  const double ratio = spring_ratio(scene);
  if (ratio <= bound.max_spring_ratio) return scene;
  // k_l / nu0 is proportional to Re at fixed R0, tau_out and physics: scale, then round down to
  // two significant digits so that the bound holds and the directory name stays short.
  const double re = scene.flow.reynolds * bound.max_spring_ratio / ratio;
  const double unit = std::pow(10.0, std::floor(std::log10(re)) - 1);
  scene.flow.reynolds = std::floor(re / unit * (1 + 1e-12)) * unit;
  // One decimal digit of round-off must not lift it past the bound.
  while (spring_ratio(scene) > bound.max_spring_ratio) scene.flow.reynolds -= unit;
  return scene;
}

}  // namespace rbc::study
