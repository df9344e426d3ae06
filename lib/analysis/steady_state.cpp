#include "analysis/steady_state.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace rbc::analysis {

std::size_t mser_truncation(std::span<const double> series, std::size_t batch) {
  const std::size_t n = series.size() / batch;
  if (n < 4) return 0;  // too short to tell a transient from the steady state
  std::vector<double> means(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t k = 0; k < batch; ++k) s += series[i * batch + k];
    means[i] = s / static_cast<double>(batch);
  }
  // Centre first, so the suffix-sum variance does not cancel for a nearly constant series.
  double centre = 0.0;
  for (const double m : means) centre += m;
  centre /= static_cast<double>(n);
  for (double& m : means) m -= centre;
  // Suffix sums give every MSER(d) in one pass.
  double sum = 0.0;
  double sum_sq = 0.0;
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_d = 0;
  std::vector<double> stat(n);
  for (std::size_t d = n; d-- > 0;) {
    sum += means[d];
    sum_sq += means[d] * means[d];
    const double m = static_cast<double>(n - d);
    stat[d] = (sum_sq - sum * sum / m) / (m * m);
  }
  for (std::size_t d = 0; d <= n / 2; ++d)
    if (stat[d] < best) {
      best = stat[d];
      best_d = d;
    }
  return best_d * batch;
}

std::size_t steady_start(std::span<const double> first, std::span<const double> second) {
  std::size_t start = mser_truncation(first);
  if (!second.empty()) start = std::max(start, mser_truncation(second));
  return start;
}

}  // namespace rbc::analysis
