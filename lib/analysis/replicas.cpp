#include "analysis/replicas.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rbc::analysis {

Pooled pool_estimate(const std::vector<double>& means, const std::vector<double>& errors) {
  if (means.size() < 2 || errors.size() != means.size())
    throw std::invalid_argument("pool_estimate: needs two or more means, each with its error");
  const auto n = static_cast<double>(means.size());
  double mean = 0, within = 0, typical = 0;
  for (std::size_t k = 0; k < means.size(); ++k) {
    mean += means[k] / n;
    within += errors[k] * errors[k] / n;
    typical += errors[k] / n;
  }
  double between = 0;
  for (const double m : means) between += (m - mean) * (m - mean) / (n - 1);
  return {mean, std::sqrt(std::max(between, within) / n), std::sqrt(between), typical};
}

}  // namespace rbc::analysis
