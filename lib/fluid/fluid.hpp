#pragma once
// A D2Q9 fluid: populations, optional per-node force and relaxation-time fields, and the time
// step. State convention: the stored buffer holds post-collision populations with ghosts
// filled, so the populations *at* a node (pre-collision, the ones moments are taken from)
// are pulled from its upstream neighbours.
//
// One time step, in this order:
//   1. the caller sets the per-node force field for time t (zero without cells);
//   2. step(): pull f_i(x - c_i), take rho and u = (sum f_i c_i + F/2)/rho, relax towards
//      equilibrium with Guo's forcing, write to the other buffer, swap, fill its ghosts.
//      With a per-node force field, u(t) is also kept (velocity_x/y) for the immersed boundary:
//      it is the velocity of time t consistent with the force of time t.
#include <span>
#include <vector>

#include "fluid/collide_stream.hpp"
#include "fluid/fluid_config.hpp"
#include "fluid/populations.hpp"

namespace rbc::fluid {

struct Moments {
  double rho;
  double ux;
  double uy;
};

/// What a restart needs (checkpoints): the stored populations, ghosts included, and the force
/// and velocity fields of the last step (observables between steps add half the force). The
/// other buffer is not part of it: a step overwrites all of it before reading.
struct FluidState {
  std::vector<double> populations;  ///< the stored deviations of all nine, as double (exact)
  std::vector<double> force_x, force_y, velocity_x, velocity_y;  ///< empty without a force field
};

class Fluid {
 public:
  explicit Fluid(const FluidConfig& config);  // throws std::invalid_argument on bad config

  const FluidConfig& config() const { return config_; }
  int nx() const { return config_.nx; }
  int ny() const { return config_.ny; }

  /// Sets every node to equilibrium at the given density and velocity, (x, y) the node index.
  template <class Field>  // Field: (int x, int y) -> Moments
  void initialise(Field&& field) {
    for (int y = 0; y < ny(); ++y)
      for (int x = 0; x < nx(); ++x) {
        const Moments m = field(x, y);
        for (std::size_t i = 0; i < d2q9::Q; ++i)
          current_.set(i, x, y, d2q9::equilibrium(i, m.rho, m.ux, m.uy));
      }
    refresh_ghosts();
  }

  /// Per-node force density added to the uniform body force; allocated on first use (with the
  /// velocity fields below).
  std::span<double> force_x();
  std::span<double> force_y();
  /// Whether the force field exists (the kernel then reads it at every node, and costs more).
  bool has_force_field() const { return !force_x_.empty(); }
  /// Velocity (sum f_i c_i + F/2)/rho of every node at the start of the last step(), the one
  /// its collision used; written only while a force field exists (else empty).
  std::span<const double> velocity_x() const { return velocity_x_; }
  std::span<const double> velocity_y() const { return velocity_y_; }
  /// Per-node relaxation time (viscosity contrast); allocated on first use, filled with tau.
  std::span<double> tau();
  void drop_tau_field();
  /// Whether the per-node relaxation time exists (else the kernel uses the uniform tau).
  bool has_tau_field() const { return !tau_.empty(); }
  /// Index of node (x, y) in the per-node fields.
  std::size_t node(int x, int y) const { return current_.index(x, y); }

  void step();

  /// Density and velocity at a node, from the populations at it plus half the force.
  Moments moments(int x, int y) const;
  /// Total mass over fluid nodes.
  double mass() const;
  const Populations& populations() const { return current_; }
  Populations& populations() { return current_; }
  /// Re-derives the ghost layer (after the populations were edited or read in).
  void refresh_ghosts();

  FluidState state() const;
  /// Continues from `s` exactly; throws std::invalid_argument if it is of another lattice.
  void restore(const FluidState& s);

 private:
  double node_force_x(int x, int y) const;
  double node_force_y(int x, int y) const;
  void allocate_force_fields();

  FluidConfig config_;
  Populations current_;
  Populations next_;
  std::vector<double> force_x_;
  std::vector<double> force_y_;
  std::vector<double> velocity_x_;
  std::vector<double> velocity_y_;
  std::vector<double> tau_;
};

}  // namespace rbc::fluid
