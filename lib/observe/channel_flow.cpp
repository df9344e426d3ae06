#include "observe/channel_flow.hpp"

#include <algorithm>
#include <cmath>

namespace rbc::observe {

ChannelFlowSample sample_channel_flow(const fluid::Fluid& fluid) {
  ChannelFlowSample s;
  s.velocity.assign(static_cast<std::size_t>(fluid.ny()), 0.0);
  double max_u2 = 0.0;
  for (int y = 0; y < fluid.ny(); ++y) {
    double row_u = 0.0;
    for (int x = 0; x < fluid.nx(); ++x) {
      const fluid::Moments m = fluid.moments(x, y);
      row_u += m.ux;
      max_u2 = std::max(max_u2, m.ux * m.ux + m.uy * m.uy);
    }
    s.velocity[static_cast<std::size_t>(y)] = row_u / fluid.nx();
  }
  double sum = 0.0;
  for (const double u : s.velocity) sum += u;
  s.mean_velocity = sum / fluid.ny();
  s.mass = fluid.mass();
  s.max_mach = std::sqrt(3.0 * max_u2);
  return s;
}

}  // namespace rbc::observe
