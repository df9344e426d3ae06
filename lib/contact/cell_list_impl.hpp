#pragma once
// Template body of CellList::for_each_pair (included by cell_list.hpp).
#include <cmath>

namespace rbc::contact {

template <class Pair>
void CellList::for_each_pair(std::span<const membrane::Vec2> nodes, Pair&& pair) const {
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
          const std::size_t i = order_[a];
          for (std::size_t b = (other == home ? a + 1 : start_[other]); b < start_[other + 1]; ++b) {
            const std::size_t j = order_[b];
            membrane::Vec2 d = nodes[i] - nodes[j];
            d.x -= length_ * std::round(d.x / length_);
            if (d.x * d.x + d.y * d.y < range2_) {
              if (i < j)
                pair(i, j, d);
              else
                pair(j, i, -d);
            }
          }
        }
      }
    }
}

}  // namespace rbc::contact
