#pragma once
// Template body of for_each_inside (included by interior.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

namespace rbc::ibm {

template <class Run>
void for_each_inside_run(std::span<const membrane::Vec2> r, const LatticeShape& lattice,
                         std::vector<std::vector<double>>& rows, Run&& run) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const membrane::Vec2& p : r) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  // Rows whose centre j + 1/2 lies in [lo, hi).
  const int j_first = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
  const int j_end = std::min(lattice.ny, static_cast<int>(std::ceil(hi - 0.5)));
  if (j_end <= j_first) return;
  const std::size_t count = static_cast<std::size_t>(j_end - j_first);
  if (rows.size() < count) rows.resize(count);
  for (std::size_t k = 0; k < count; ++k) rows[k].clear();

  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    const membrane::Vec2 p = r[i];
    const membrane::Vec2 q = r[(i + 1) % n];
    if (p.y == q.y) continue;
    const double y_min = std::min(p.y, q.y), y_max = std::max(p.y, q.y);
    const int a = std::max(j_first, static_cast<int>(std::ceil(y_min - 0.5)));
    const int b = std::min(j_end, static_cast<int>(std::ceil(y_max - 0.5)));
    const double slope = (q.x - p.x) / (q.y - p.y);
    for (int j = a; j < b; ++j)
      rows[static_cast<std::size_t>(j - j_first)].push_back(p.x + (j + 0.5 - p.y) * slope);
  }
  for (std::size_t k = 0; k < count; ++k) {
    std::vector<double>& xs = rows[k];
    std::sort(xs.begin(), xs.end());
    const int y = j_first + static_cast<int>(k);
    for (std::size_t c = 0; c + 1 < xs.size(); c += 2) {
      // Columns whose centre i + 1/2 lies in [xs[c], xs[c+1]).
      int i_first = static_cast<int>(std::ceil(xs[c] - 0.5));
      const int length = std::min(lattice.nx, static_cast<int>(std::ceil(xs[c + 1] - 0.5)) - i_first);
      if (length <= 0) continue;
      i_first %= lattice.nx;
      if (i_first < 0) i_first += lattice.nx;
      const int i_end = i_first + length;  // split where the run wraps past x = L
      run(y, i_first, std::min(i_end, lattice.nx));
      if (i_end > lattice.nx) run(y, 0, i_end - lattice.nx);
    }
  }
}

template <class Inside>
void for_each_inside(std::span<const membrane::Vec2> r, const LatticeShape& lattice,
                     std::vector<std::vector<double>>& rows, Inside&& inside) {
  for_each_inside_run(r, lattice, rows, [&](int y, int x_begin, int x_end) {
    for (int x = x_begin; x < x_end; ++x) inside(x, y);
  });
}

}  // namespace rbc::ibm
