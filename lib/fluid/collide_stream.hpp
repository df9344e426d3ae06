#pragma once
// The fused pull-stream + collide kernel: for every fluid node, gather f_i from x - c_i in `src`
// (post-collision values of the previous step, ghosts filled), relax, add Guo's forcing, write
// the post-collision values to `dst` at x. Two buffers, one read and one write per population.
#include <cstddef>

#include "fluid/fluid_config.hpp"
#include "fluid/populations.hpp"

namespace rbc::fluid {

/// Optional per-node fields (indexed like Populations::index); null when not in use, so the
/// kernel specialisation without them reads no extra memory.
struct NodeFields {
  const double* force_x = nullptr;  ///< added to the uniform body force
  const double* force_y = nullptr;
  const double* tau = nullptr;      ///< replaces the uniform relaxation time
  /// Written where force_x is set: the velocity (sum f_i c_i + F/2)/rho at each node before
  /// collision, the one the collision used (the immersed boundary interpolates it).
  double* velocity_x = nullptr;
  double* velocity_y = nullptr;
};

/// Collide-stream rows [y_begin, y_end) of `src` into `dst`.
void collide_stream(const Populations& src, Populations& dst, const FluidConfig& config,
                    const NodeFields& fields, int y_begin, int y_end);

}  // namespace rbc::fluid
