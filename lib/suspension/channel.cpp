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
  c.wall_speed_bottom = -p.wall_speed;
  c.wall_speed_top = p.wall_speed;
  return c;
}

CouplingConfig coupling_config(const units::Scene& scene, const units::LatticeParameters& p) {
  CouplingConfig c;
  c.membrane = {p.stretching_constant, p.area_constant, p.bending_constant, p.node_spacing,
                p.cell_area};
  c.kernel = ibm::parse_kernel(scene.numerics.kernel);
  c.wall_strength = p.wall_repulsion;
  c.pairs = {p.lj_epsilon, p.sigma, p.cutoff, p.contact_epsilon};
  c.tau_in = p.tau_in;
  return c;
}

void start_flow(fluid::Fluid& fluid, const units::Scene& scene, const units::LatticeParameters& p) {
  const double w = p.ny;
  const bool shear = scene.flow.kind == "shear";
  fluid.initialise([&](int, int y) {
    const double yy = y + 0.5;
    const double u = shear ? p.max_velocity * (2.0 * yy / w - 1.0)
                           : 4.0 * p.max_velocity * yy * (w - yy) / (w * w);
    return fluid::Moments{1.0, u, 0.0};
  });
}

double cell_free_mean_velocity(const units::Scene& scene, const units::LatticeParameters& p) {
  return fluid::lattice_poiseuille_mean(p.force, p.tau_out,
                                        fluid::parse_collision(scene.numerics.collision), p.ny);
}

}  // namespace rbc::suspension
