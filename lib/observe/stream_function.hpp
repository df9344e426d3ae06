#pragma once
// The stream function of a 2D channel flow in a frame moving at velocity U along x, from one
// field snapshot (observe/field_snapshot.hpp). In incompressible 2D flow the streamlines are
// the level lines of psi, with u_x - U = d psi / dy and u_y = -d psi / dx; integrating from the
// lower wall (psi = 0 there) by the midpoint rule over the node rows y = j + 1/2:
//     psi(x, j + 1) = sum_{k <= j} (u_x(x, k) - U),
// so psi at the upper wall is the flux through section x in the moving frame — the same for
// every x in steady incompressible flow (the test of a field snapshot).
#include <vector>

#include "observe/field_snapshot.hpp"

namespace rbc::observe {

/// psi at the row edges y = 0 ... ny: (ny + 1) values per column x, column after column.
std::vector<double> stream_function(const FieldSnapshot& f, double frame_velocity);

/// The mean of u_x over the nodes inside cells: the velocity of the cells' frame. Throws
/// std::invalid_argument when no node is inside a cell.
double cells_velocity(const FieldSnapshot& f);

}  // namespace rbc::observe
