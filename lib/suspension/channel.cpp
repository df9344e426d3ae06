#include "suspension/channel.hpp"

#include "fluid/poiseuille.hpp"

namespace rbc::suspension {

fluid::FluidConfig channel_config(const units::Scene& scene, const units::LatticeParameters& p) {
  fluid::FluidConfig c;
  c.nx = p.nx;
  c.ny = p.ny;
  c.collision = fluid::parse_collision(scene.numerics.collision);
  c.cross = fluid::CrossBoundary::walls;
  c.tau = p.tau_out;
  c.force_x = p.force;
  return c;
}

void start_poiseuille(fluid::Fluid& fluid, const units::LatticeParameters& p) {
  const double w = p.ny;
  fluid.initialise([&](int, int y) {
    const double yy = y + 0.5;
    return fluid::Moments{1.0, 4.0 * p.max_velocity * yy * (w - yy) / (w * w), 0.0};
  });
}

double cell_free_mean_velocity(const units::Scene& scene, const units::LatticeParameters& p) {
  return fluid::lattice_poiseuille_mean(p.force, p.tau_out,
                                        fluid::parse_collision(scene.numerics.collision), p.ny);
}

}  // namespace rbc::suspension
