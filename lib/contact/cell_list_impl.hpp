#pragma once
// Template body of CellList::for_each_pair (included by cell_list.hpp).
#include <cmath>

namespace rbc::contact {

template <class Pair>
void CellList::for_each_pair(Pair&& pair) const {
  const double half = 0.5 * length_;
  for (int by = 0; by < bins_y_; ++by)
    for (int bx = 0; bx < bins_x_; ++bx) {
      const auto home = static_cast<std::size_t>(by * bins_x_ + bx);
      // Half of the neighbourhood (self, E, NW, N, NE), so each pair of bins is seen once (the
      // constructor ensures three bins across x, so periodic neighbours never coincide).
      const int dx_[5] = {0, 1, -1, 0, 1};
      const int dy_[5] = {0, 0, 1, 1, 1};
      for (int k = 0; k < 5; ++k) {
        const int ny = by + dy_[k];
        if (ny >= bins_y_) continue;
        const int nx = ((bx + dx_[k]) % bins_x_ + bins_x_) % bins_x_;
        const auto other = static_cast<std::size_t>(ny * bins_x_ + nx);
        for (std::size_t a = start_[home]; a < start_[home + 1]; ++a) {
          const double xa = x_[a], ya = y_[a];
          const std::size_t ga = group_[a];
          for (std::size_t b = (other == home ? a + 1 : start_[other]); b < start_[other + 1]; ++b) {
            if (grouped_ && group_[b] == ga) continue;  // same cell: before any arithmetic
            double dx = xa - x_[b];
            if (dx > half) dx -= length_;  // wrapped x: |dx| < L, one correction suffices
            else if (dx < -half) dx += length_;
            const double dy = ya - y_[b];
            if (dx * dx + dy * dy >= range2_) continue;
            const std::size_t i = order_[a], j = order_[b];
            if (i < j)
              pair(i, j, membrane::Vec2{dx, dy});
            else
              pair(j, i, membrane::Vec2{-dx, -dy});
          }
        }
      }
    }
}

}  // namespace rbc::contact
