#pragma once
// What a fluid solver is asked to be: lattice size, collision model, boundaries, forcing.
#include <string_view>

namespace rbc::fluid {

enum class Collision { bgk, trt };

/// Boundaries across the channel (y). In x the lattice is always periodic.
enum class CrossBoundary {
  walls,     ///< half-way bounce-back at y = 0 and y = ny (walls may slide in x)
  periodic,  ///< fully periodic box (shear-wave and momentum tests)
};

/// TRT "magic" parameter (tau+ - 1/2)(tau- - 1/2). 3/16 puts the half-way bounce-back wall
/// exactly half-way for Poiseuille flow (Ginzburg, Verhaeghe, d'Humieres, Commun. Comput. Phys. 3, 2008).
inline constexpr double trt_magic = 3.0 / 16.0;

struct FluidConfig {
  int nx = 0;  ///< nodes along the channel (periodic)
  int ny = 0;  ///< nodes across; with walls the channel width is W = ny (walls half-way)
  Collision collision = Collision::bgk;
  CrossBoundary cross = CrossBoundary::walls;
  double tau = 1.0;           ///< relaxation time where no per-node field is set
  double force_x = 0.0;       ///< uniform body force density (pressure gradient), lattice units
  double force_y = 0.0;
  double wall_speed_bottom = 0.0;  ///< x-velocity of the wall at y = 0
  double wall_speed_top = 0.0;     ///< x-velocity of the wall at y = ny
};

Collision parse_collision(std::string_view name);  // throws std::invalid_argument
std::string_view to_string(Collision c);

}  // namespace rbc::fluid
