#pragma once
// Cells in a lattice Boltzmann fluid, coupled by the immersed-boundary method.
//
// One time step t -> t+1, in this order (Krueger et al. 2017, sec. 11.3):
//   1. node forces f(X(t)): membrane (stretching, area, bending), wall repulsion, and between
//      nodes of different cells adhesion and contact (contact/pair_potential.hpp);
//   2. spread them onto the lattice force field F(x, t) with the kernel at X(t);
//   3. fluid step: u(x, t) = (sum f_i c_i + F/2)/rho is the velocity the collision uses and the
//      one kept for step 4 (the half-force correction makes it the physical velocity at t);
//      collide with Guo's forcing, stream;
//   4. interpolate u(x, t) at X(t) with the same stencils and move the nodes:
//      X(t+1) = X(t) + u(X(t)) dt (no slip: the membrane moves with the fluid);
//   5. with a viscosity contrast, re-mark the nodes inside cells with tau_in.
// Without cells a step is the plain fluid step (no force or velocity fields).
// Guards (step 4): a node moving more than 0.5 lattice units in one step, or crossing a wall,
// stops the run with a StepFailure naming the cell, the node and the cause.
#include <optional>
#include <stdexcept>
#include <vector>

#include "contact/pair_list.hpp"
#include "contact/pair_potential.hpp"
#include "contact/wall_repulsion.hpp"
#include "fluid/fluid.hpp"
#include "ibm/interior.hpp"
#include "ibm/kernel.hpp"
#include "ibm/stencil.hpp"
#include "membrane/membrane_model.hpp"
#include "suspension/cells.hpp"

namespace rbc::suspension {

/// Largest distance a membrane node may travel in one time step.
inline constexpr double max_node_step = 0.5;
/// Shape drifts at which a run is stopped: ten times the quality targets (area 0.1 %,
/// perimeter 1 %) that the default stiffnesses meet; beyond these the membrane model has
/// broken down and the results mean nothing. Smaller drifts are reported in avg.json.
inline constexpr double max_area_drift = 0.01;
inline constexpr double max_perimeter_drift = 0.1;
/// Skin of the Verlet list of node pairs between cells (lattice units): the list is rebuilt once
/// a node has moved half the skin. A wider skin lists more pairs, a narrower one rebuilds more
/// often; the balance is measured in docs/performance.md (`pair_list_build_dense`).
inline constexpr double pair_list_skin = 0.5;

class StepFailure : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CouplingConfig {
  membrane::MembraneModel membrane;
  ibm::Kernel kernel = ibm::Kernel::peskin4;
  double wall_strength = 0;  ///< wall repulsion at the wall (range: the kernel's half-width)
  contact::PairPotential pairs;  ///< adhesion and contact between cells
  double tau_in = 0;         ///< inside cells; equal to the fluid's tau: no interior marking
};

/// Largest relative drifts of area |s - s0|/s0 and perimeter |P - N l0|/(N l0) over all cells.
struct ShapeDrift {
  double area = 0;
  double perimeter = 0;
  std::size_t worst_area_cell = 0;
  std::size_t worst_perimeter_cell = 0;
};

/// Where the coupled steps' wall time went since construction (or restore), in seconds, as
/// thread 0 saw it between the step's barriers. A diagnostic, not state: seven clock reads a
/// step, negligible beside the step itself.
struct StepTimes {
  double forces = 0;         ///< membrane, wall and pair forces (pair list updates included)
  double stencils = 0;       ///< kernel stencils of all nodes, clearing the force field
  double spreading = 0;
  double fluid = 0;          ///< the lattice Boltzmann step
  double interpolation = 0;  ///< node velocities, moves and their guards
  double interior = 0;       ///< inside/outside fill of the relaxation time (lambda != 1)
  std::size_t steps = 0;
};

/// What a step depends on that is not re-derived from the nodes (checkpoints): the fluid, the
/// nodes and their last velocities, and the pair list's last build. Forces and stencils are
/// recomputed at every step and the relaxation-time field is re-marked from the nodes.
struct SuspensionState {
  fluid::FluidState fluid;
  std::vector<membrane::Vec2> nodes;
  std::vector<membrane::Vec2> node_velocities;
  std::vector<membrane::Vec2> pair_reference;  ///< empty without a pair list or before its build
  std::size_t pair_builds = 0;
};

class Suspension {
 public:
  Suspension(const fluid::FluidConfig& fluid, Cells cells, const CouplingConfig& coupling);

  void step();  ///< throws StepFailure

  fluid::Fluid& fluid() { return fluid_; }
  const fluid::Fluid& fluid() const { return fluid_; }
  const Cells& cells() const { return cells_; }
  /// Node velocities u(X(t)) of the last step.
  std::span<const membrane::Vec2> node_velocities() const { return velocities_; }
  const CouplingConfig& coupling() const { return coupling_; }
  ShapeDrift shape_drift() const;

  const StepTimes& step_times() const { return times_; }

  SuspensionState state() const;
  /// Continues from `s` bit for bit; throws std::invalid_argument if it is of another scene.
  void restore(const SuspensionState& s);

 private:
  void compute_forces();  // inside a parallel region
  void mark_interior();
  [[noreturn]] void report_failure() const;  // names the first node that failed a guard

  fluid::Fluid fluid_;
  Cells cells_;
  CouplingConfig coupling_;
  ibm::LatticeShape lattice_;
  std::optional<contact::WallRepulsion> walls_;
  std::optional<ibm::InteriorMap> interior_;
  std::optional<contact::PairList> neighbours_;  ///< with two cells or more
  std::vector<membrane::Vec2> forces_;
  std::vector<membrane::Vec2> velocities_;
  std::vector<ibm::Stencil> stencils_;
  StepTimes times_;
};

}  // namespace rbc::suspension
