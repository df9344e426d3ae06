#pragma once
// What is measured of the fluid in the channel at one instant.
#include <vector>

#include "fluid/fluid.hpp"

namespace rbc::observe {

struct ChannelFlowSample {
  double mean_velocity = 0.0;    ///< <u_x> over the channel: the suspension flux P / W
  double mass = 0.0;             ///< sum of populations over fluid nodes
  double max_mach = 0.0;         ///< max |u| / cs over fluid nodes
  std::vector<double> velocity;  ///< u_x(y) averaged over x, one value per row
};

/// Moments taken from the populations at each node plus half the force (Guo).
ChannelFlowSample sample_channel_flow(const fluid::Fluid& fluid);

}  // namespace rbc::observe
