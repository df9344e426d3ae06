#pragma once
// Weighted linear least squares of y(x) = sum_k c_k x^{p_k} over chosen powers p_k
// (GSL gsl_multifit_wlinear), with the covariance of the coefficients. When the fit is worse
// than the errors allow (chi^2/dof > 1) the covariance is scaled by chi^2/dof (the Birge
// ratio), so an imperfect model widens the errors instead of hiding behind them.
#include <span>
#include <vector>

namespace rbc::fit {

struct PolynomialFit {
  std::vector<int> powers;
  std::vector<double> coefficients;
  std::vector<double> covariance;  ///< row-major, powers.size() squared, scaled as above
  double chi2 = 0;
  int dof = 0;

  double operator()(double x) const;
  double derivative(double x) const;
};

/// sigma: the standard errors of y (all > 0). Needs more points than powers.
PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y,
                             std::span<const double> sigma, const std::vector<int>& powers);

}  // namespace rbc::fit
