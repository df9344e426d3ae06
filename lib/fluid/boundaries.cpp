#include "fluid/boundaries.hpp"

namespace rbc::fluid {
namespace {

using d2q9::Q;

void periodic_x(Populations& f) {
  const int nx = f.nx();
  for (std::size_t i = 0; i < Q; ++i) {
    for (int y = 0; y < f.ny(); ++y) {
      f.deviation(i, -1, y) = f.deviation(i, nx - 1, y);
      f.deviation(i, nx, y) = f.deviation(i, 0, y);
    }
  }
}

void periodic_y(Populations& f) {
  const int ny = f.ny();
  for (std::size_t i = 0; i < Q; ++i) {
    for (int x = -1; x <= f.nx(); ++x) {  // corners too: they are images of ghost columns
      f.deviation(i, x, -1) = f.deviation(i, x, ny - 1);
      f.deviation(i, x, ny) = f.deviation(i, x, 0);
    }
  }
}

/// Bounce-back for the directions d leaving a wall whose adjacent fluid row is `row`; the ghost
/// row is `ghost` (one step beyond the wall), `into` the sign of c_y pointing into the wall.
void bounce_back(Populations& f, int row, int ghost, int into, double wall_speed) {
  for (std::size_t d = 0; d < Q; ++d) {
    if (d2q9::cy[d] != -into) continue;
    const std::size_t o = d2q9::opposite[d];
    const double correction = 2.0 * d2q9::w[d] * d2q9::cx[d] * wall_speed / d2q9::cs2;
    // w_d = w_o, so the deviations bounce back as the populations do.
    for (int x = 0; x < f.nx(); ++x)
      f.deviation(d, x - d2q9::cx[d], ghost) =
          static_cast<Stored>(static_cast<double>(f.deviation(o, x, row)) + correction);
  }
}

}  // namespace

void fill_ghosts(Populations& f, const FluidConfig& config) {
  periodic_x(f);
  if (config.cross == CrossBoundary::periodic) {
    periodic_y(f);
  } else {
    bounce_back(f, 0, -1, -1, config.wall_speed_bottom);
    bounce_back(f, f.ny() - 1, f.ny(), +1, config.wall_speed_top);
  }
}

}  // namespace rbc::fluid
