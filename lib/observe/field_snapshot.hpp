#pragma once
// The fluid fields at one instant, for pictures and the stream function (raw.h5 group
// "fields"): velocity and density (with the half-force correction, as in the collision) and
// the fraction of each node inside a cell (0 or 1: the scanline fill of ibm/interior.hpp).
// Row-major over the lattice: index y * nx + x.
#include <vector>

#include "suspension/suspension.hpp"

namespace rbc::observe {

struct FieldSnapshot {
  int nx = 0;
  int ny = 0;
  std::vector<double> velocity_x, velocity_y, density, inside;
};

FieldSnapshot field_snapshot(const suspension::Suspension& s);

}  // namespace rbc::observe
