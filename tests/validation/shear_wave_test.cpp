// Decaying shear wave u_x = U sin(k y) in a fully periodic box: the amplitude decays as
// exp(-nu_eff k^2 t). nu_eff is measured from the simulation and compared with
//  - the nominal viscosity (tau - 1/2)/3, which holds at long wavelength (error O(k^2)), and
//  - the linear stability of the scheme itself: the shear-mode eigenvalue of
//    M(k) = S(k) C, S = diag(exp(-i k.c_j)) streaming, C the linearised collision
//    (Lallemand & Luo, Phys. Rev. E 61, 6546, 2000), which the simulation must match closely.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>

#include "fluid/fluid.hpp"

namespace rbc::fluid {
namespace {

using d2q9::Q;

/// u_x = U sin(k y) in a fully periodic box one node long, and its sine amplitude.
struct ShearWave {
  ShearWave(Collision collision, double tau, int wavelength)
      : k(2.0 * std::numbers::pi / wavelength), fluid([&] {
          FluidConfig c;
          c.nx = 1;
          c.ny = wavelength;
          c.collision = collision;
          c.tau = tau;
          c.cross = CrossBoundary::periodic;
          return c;
        }()) {
    fluid.initialise([&](int, int y) { return Moments{1.0, 1e-4 * std::sin(k * y), 0.0}; });
  }
  double amplitude() const {
    double a = 0.0;
    for (int y = 0; y < fluid.ny(); ++y) a += fluid.moments(0, y).ux * std::sin(k * y);
    return a;
  }
  double k;
  Fluid fluid;
};

double measured_viscosity(Collision collision, double tau, int wavelength) {
  ShearWave wave(collision, tau, wavelength);
  Fluid& fluid = wave.fluid;
  const double k = wave.k;
  const auto amplitude = [&] { return wave.amplitude(); };
  const double nominal = d2q9::viscosity(tau);
  // Let the non-hydrodynamic modes die out, then time the decay over a fixed factor.
  const int settle = static_cast<int>(std::ceil(40.0 * tau));
  const int span = static_cast<int>(std::ceil(1.0 / (nominal * k * k)));
  for (int s = 0; s < settle; ++s) fluid.step();
  const double a0 = amplitude();
  for (int s = 0; s < span; ++s) fluid.step();
  return -std::log(amplitude() / a0) / (k * k * span);
}

int sign_changes(Collision collision, double tau, int wavelength, int steps) {
  ShearWave wave(collision, tau, wavelength);
  Fluid& fluid = wave.fluid;
  int changes = 0;
  double last = 1.0;
  for (int s = 0; s < steps; ++s) {
    fluid.step();
    const double a = wave.amplitude();
    changes += (a < 0) != (last < 0);
    last = a;
  }
  return changes;
}

/// The shear-mode eigenvalue of one time step.
std::complex<double> shear_eigenvalue(Collision collision, double tau, int wavelength) {
  using Matrix = Eigen::Matrix<std::complex<double>, Q, Q>;
  const double k = 2.0 * std::numbers::pi / wavelength;
  const double omega_plus = 1.0 / tau;
  const double omega_minus =
      collision == Collision::bgk ? omega_plus : 1.0 / (trt_magic / (tau - 0.5) + 0.5);
  // Linearised equilibrium about rest: f_eq = E f with rho = sum f, j = sum f c.
  Matrix sym_eq, anti_eq, sym, anti;
  const auto at = [](std::size_t i) { return static_cast<Eigen::Index>(i); };
  for (std::size_t i = 0; i < Q; ++i)
    for (std::size_t j = 0; j < Q; ++j) {
      const double cc = d2q9::cx[i] * d2q9::cx[j] + d2q9::cy[i] * d2q9::cy[j];
      sym_eq(at(i), at(j)) = d2q9::w[i];
      anti_eq(at(i), at(j)) = 3.0 * d2q9::w[i] * cc;
      const double same = i == j ? 0.5 : 0.0;
      const double opp = d2q9::opposite[i] == j ? 0.5 : 0.0;
      sym(at(i), at(j)) = same + opp;
      anti(at(i), at(j)) = same - opp;
    }
  const Matrix collide = Matrix::Identity() - omega_plus * (sym - sym_eq) -
                         omega_minus * (anti - anti_eq);
  Matrix stream = Matrix::Zero();
  for (std::size_t i = 0; i < Q; ++i)
    stream(at(i), at(i)) = std::exp(std::complex<double>(0.0, -k * d2q9::cy[i]));
  const Eigen::ComplexEigenSolver<Matrix> solver(stream * collide);
  // The shear mode: the eigenvector with the largest x momentum.
  double best = -1.0;
  std::complex<double> eigenvalue;
  for (int m = 0; m < static_cast<int>(Q); ++m) {
    std::complex<double> jx = 0.0, norm = 0.0;
    for (std::size_t i = 0; i < Q; ++i) {
      jx += solver.eigenvectors()(at(i), m) * double(d2q9::cx[i]);
      norm += std::norm(solver.eigenvectors()(at(i), m));
    }
    const double weight = std::norm(jx) / std::abs(norm);
    if (weight > best) {
      best = weight;
      eigenvalue = solver.eigenvalues()(m);
    }
  }
  return eigenvalue;
}

double stability_viscosity(Collision collision, double tau, int wavelength) {
  const double k = 2.0 * std::numbers::pi / wavelength;
  return -std::log(std::abs(shear_eigenvalue(collision, tau, wavelength))) / (k * k);
}

double relative_error(Collision collision, double tau, int wavelength) {
  return measured_viscosity(collision, tau, wavelength) / d2q9::viscosity(tau) - 1.0;
}

TEST(ShearWave, MatchesLinearStabilityOfTheScheme) {
  for (const Collision collision : {Collision::bgk, Collision::trt})
    for (const double tau : {0.6, 1.0, 5.5})
      for (const int wavelength : {32, 64, 128}) {
        const double measured = measured_viscosity(collision, tau, wavelength);
        const double theory = stability_viscosity(collision, tau, wavelength);
        std::cout << to_string(collision) << " tau " << tau << " wavelength " << wavelength
                  << ": nu_eff / nu = " << measured / d2q9::viscosity(tau)
                  << " (linear stability " << theory / d2q9::viscosity(tau) << ", eigenvalue "
                  << shear_eigenvalue(collision, tau, wavelength) << ")\n";
        const std::complex<double> mode = shear_eigenvalue(collision, tau, wavelength);
        if (std::abs(mode.imag()) > 1e-9) {
          // TRT at tau+ = 5.5 (omega- = 1.86), wavelength 32: the shear mode has merged with a
          // kinetic mode into a complex pair, so the wave oscillates while it decays and a
          // log of amplitude ratios means nothing. Check it does oscillate within a period.
          EXPECT_GT(sign_changes(collision, tau, wavelength,
                                 static_cast<int>(2.0 * std::numbers::pi / std::arg(mode))),
                    0);
          continue;
        }
        EXPECT_NEAR(measured / theory, 1.0, 2e-3)
            << to_string(collision) << " tau " << tau << " wavelength " << wavelength;
      }
}

TEST(ShearWave, NominalViscosityAtLongWavelengthWithSecondOrderError) {
  for (const double tau : {0.6, 1.0}) {
    const double e64 = relative_error(Collision::bgk, tau, 64);
    const double e32 = relative_error(Collision::bgk, tau, 32);
    EXPECT_LT(std::abs(e64), 0.01) << "tau " << tau;
    EXPECT_GT(std::abs(e32 / e64), 3.5) << "tau " << tau;  // at least second order in k
  }
  // At tau = 0.6 the k^2 term is there and the ratio is 4; at tau = 1 the k^2 coefficient of
  // BGK's shear mode vanishes and the error falls at fourth order (ratio 16).
  const double r06 = relative_error(Collision::bgk, 0.6, 32) / relative_error(Collision::bgk, 0.6, 64);
  EXPECT_NEAR(r06, 4.0, 0.3);
  const double r1 = relative_error(Collision::bgk, 1.0, 32) / relative_error(Collision::bgk, 1.0, 64);
  EXPECT_NEAR(r1, 16.0, 1.0);
}

TEST(ShearWave, BgkAtTauFivePointFiveDecaysTooSlowlyAtShortWavelength) {
  // Independently measured: -37 % at wavelength 32, -9 % at 64, -2 % at 128.
  EXPECT_NEAR(relative_error(Collision::bgk, 5.5, 32), -0.37, 0.015);
  EXPECT_NEAR(relative_error(Collision::bgk, 5.5, 64), -0.09, 0.01);
  EXPECT_NEAR(relative_error(Collision::bgk, 5.5, 128), -0.02, 0.005);
}

}  // namespace
}  // namespace rbc::fluid
