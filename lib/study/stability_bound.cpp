#include "study/stability_bound.hpp"

#include <algorithm>
#include <cmath>

#include "units/lattice_parameters.hpp"

namespace rbc::study {

double spring_ratio(const units::Scene& scene) {
  const units::LatticeParameters p = units::derive(scene);
  return p.stretching_constant / p.viscosity;
}

units::Scene with_adhesion_springs(units::Scene scene, double ratio) {
  if (ratio <= 0) return scene;
  const double floor = std::max(1.0, scene.flow.capillary);
  const double engine = std::max(floor, scene.adhesion.energy / units::adhesion_stiffness_ratio);
  const double factor = std::max(floor, scene.adhesion.energy / ratio) / engine;
  if (factor <= 1) return scene;
  // Up to two significant digits, applied as digits / 10^k so that 100 x 1.9 prints as 190.
  const int exponent = static_cast<int>(std::floor(std::log10(factor))) - 1;
  const double digits = std::ceil(factor / std::pow(10.0, exponent) * (1 - 1e-12));
  const auto scaled = [&](double k) {
    return exponent < 0 ? k * digits / std::pow(10.0, -exponent) : k * digits * std::pow(10.0, exponent);
  };
  scene.numerics.stretching = scaled(scene.numerics.stretching);
  scene.numerics.area = scaled(scene.numerics.area);
  return scene;
}

units::Scene within_stability(units::Scene scene, const StabilityBound& bound) {
  if (bound.max_spring_ratio <= 0) return scene;
  const double ratio = spring_ratio(scene);
  if (ratio <= bound.max_spring_ratio) return scene;
  // k_l / nu0 is proportional to Re at fixed R0, tau_out and physics: scale, then round down to
  // two significant digits so that the bound holds and the directory name stays short.
  // The two digits are divided by a power of ten, not multiplied by a fraction of one: 19 * 0.1
  // is 1.9000000000000001, and that would name the case's directory.
  const double re = scene.flow.reynolds * bound.max_spring_ratio / ratio;
  const int exponent = static_cast<int>(std::floor(std::log10(re))) - 1;
  const auto two_digit = [exponent](double digits) {
    return exponent < 0 ? digits / std::pow(10.0, -exponent) : digits * std::pow(10.0, exponent);
  };
  double digits = std::floor(re / std::pow(10.0, exponent) * (1 + 1e-12));
  scene.flow.reynolds = two_digit(digits);
  // One decimal digit of round-off must not lift it past the bound.
  while (spring_ratio(scene) > bound.max_spring_ratio) scene.flow.reynolds = two_digit(--digits);
  return scene;
}

}  // namespace rbc::study
