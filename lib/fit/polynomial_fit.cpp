#include "fit/polynomial_fit.hpp"

#include <gsl/gsl_multifit.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace rbc::fit {

double PolynomialFit::operator()(double x) const {
  double y = 0.0;
  for (std::size_t k = 0; k < powers.size(); ++k) y += coefficients[k] * std::pow(x, powers[k]);
  return y;
}

double PolynomialFit::derivative(double x) const {
  double d = 0.0;
  for (std::size_t k = 0; k < powers.size(); ++k)
    if (powers[k] > 0) d += coefficients[k] * powers[k] * std::pow(x, powers[k] - 1);
  return d;
}

PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y,
                             std::span<const double> sigma, const std::vector<int>& powers) {
  const std::size_t n = x.size(), p = powers.size();
  if (y.size() != n || sigma.size() != n) throw std::invalid_argument("fit: x, y, sigma differ in length");
  if (n <= p)
    throw std::invalid_argument("fit: " + std::to_string(n) + " points for " + std::to_string(p) +
                                " parameters (need more points than parameters)");
  for (const double s : sigma)
    if (!(s > 0)) throw std::invalid_argument("fit: every point needs a positive error");
  const auto matrix = [](std::size_t r, std::size_t c) {
    return std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)>(gsl_matrix_alloc(r, c), gsl_matrix_free);
  };
  const auto vector = [](std::size_t s) {
    return std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>(gsl_vector_alloc(s), gsl_vector_free);
  };
  auto X = matrix(n, p), cov = matrix(p, p);
  auto Y = vector(n), W = vector(n), c = vector(p);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < p; ++k) gsl_matrix_set(X.get(), i, k, std::pow(x[i], powers[k]));
    gsl_vector_set(Y.get(), i, y[i]);
    gsl_vector_set(W.get(), i, 1.0 / (sigma[i] * sigma[i]));
  }
  std::unique_ptr<gsl_multifit_linear_workspace, decltype(&gsl_multifit_linear_free)> work(
      gsl_multifit_linear_alloc(n, p), gsl_multifit_linear_free);
  PolynomialFit f;
  f.powers = powers;
  if (gsl_multifit_wlinear(X.get(), W.get(), Y.get(), c.get(), cov.get(), &f.chi2, work.get()) != 0)
    throw std::runtime_error("fit: GSL weighted least squares failed");
  f.dof = static_cast<int>(n - p);
  const double birge = std::max(1.0, f.chi2 / f.dof);
  for (std::size_t k = 0; k < p; ++k) {
    f.coefficients.push_back(gsl_vector_get(c.get(), k));
    for (std::size_t l = 0; l < p; ++l) f.covariance.push_back(birge * gsl_matrix_get(cov.get(), k, l));
  }
  return f;
}

}  // namespace rbc::fit
