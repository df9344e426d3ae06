#include "suspension/suspension.hpp"

#include <fmt/format.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "contact/adhesion.hpp"
#include "membrane/cell_geometry.hpp"
#include "parallel/team.hpp"

namespace rbc::suspension {

using membrane::Vec2;

namespace {
// The guards of a node's move (NaN fails both): at most max_node_step, and between the walls.
bool too_fast(Vec2 v) { return !(v.x * v.x + v.y * v.y <= max_node_step * max_node_step); }
bool outside(Vec2 r, double width) { return !(r.y > 0.0 && r.y < width); }

// This thread's contiguous part [first, second) of n items: the same split at every step.
std::pair<std::size_t, std::size_t> thread_share(std::size_t n) {
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  return {n * t / threads, n * (t + 1) / threads};
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Suspension::Suspension(const fluid::FluidConfig& fluid, Cells cells, const CouplingConfig& coupling)
    : fluid_(fluid),
      cells_(std::move(cells)),
      coupling_(coupling),
      lattice_{fluid.nx, fluid.ny},
      forces_(cells_.nodes().size()),
      velocities_(cells_.nodes().size()),
      stencils_(cells_.nodes().size()) {
  if (fluid.cross == fluid::CrossBoundary::walls)
    walls_ = contact::WallRepulsion{static_cast<double>(fluid.ny), ibm::support(coupling.kernel),
                                    coupling.wall_strength};
  if (cells_.count() == 0) return;  // the cell-free channel: the plain fluid step
  fluid_.force_x();                  // the coupled step always runs with a force field
  if (cells_.count() > 1 && coupling.pairs.range() > 0)
    neighbours_.emplace(static_cast<double>(fluid.nx), static_cast<double>(fluid.ny),
                        coupling.pairs.range(), pair_list_skin);
  if (coupling.tau_in != fluid.tau) {
    interior_.emplace(lattice_, coupling.tau_in, fluid.tau);
    mark_interior();
  }
}

void Suspension::compute_forces() {
  const std::size_t n = cells_.nodes_per_cell();
  const auto count = static_cast<std::ptrdiff_t>(cells_.count());
#pragma omp for schedule(static)
  for (std::ptrdiff_t c = 0; c < count; ++c) {
    const auto cell = static_cast<std::size_t>(c);
    const std::span<Vec2> f = std::span<Vec2>(forces_).subspan(cell * n, n);
    std::fill(f.begin(), f.end(), Vec2{});
    membrane::add_membrane_forces(coupling_.membrane, cells_.cell(cell), f);
    if (walls_)
      for (std::size_t k = 0; k < n; ++k) f[k] += walls_->force(cells_.cell(cell)[k]);
  }
  // Pairs between cells: one thread, in the pair list's fixed order (reproducible).
#pragma omp single
  if (neighbours_) {
    neighbours_->update(cells_.nodes(), n);
    contact::add_pair_forces(coupling_.pairs, *neighbours_, cells_.nodes(), forces_);
  }
}

void Suspension::mark_interior() {
  if (interior_) interior_->update(cells_.spans(), fluid_.tau());
}

void Suspension::step() {
  if (cells_.count() == 0) {
    fluid_.step();
    return;
  }
  const std::span<Vec2> nodes = cells_.nodes();
  const std::span<double> fx = fluid_.force_x();
  const std::span<double> fy = fluid_.force_y();

  // Steps 1-2. Forces and stencils are independent per cell and node. Spreading is split by
  // bands of rows, the same bands the fluid kernel gives each thread: every thread visits all
  // nodes in storage order but adds only into its own rows, so each field entry is summed in
  // the same order at any thread count (bitwise reproducible) and without races.
  double clock = now();
  const auto lap = [&clock](double& part) {
    const double t = now();
    part += t - clock;
    clock = t;
  };
  parallel::on_each_thread([&] {
    compute_forces();  // ends with a barrier
    const bool master = omp_get_thread_num() == 0;
    if (master) lap(times_.forces);
    const auto [lo, hi] = thread_share(nodes.size());
    ibm::make_stencils(coupling_.kernel, nodes.subspan(lo, hi - lo), lattice_,
                       std::span(stencils_).subspan(lo, hi - lo));
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    const int row_begin = lattice_.ny * t / threads, row_end = lattice_.ny * (t + 1) / threads;
    const auto first = static_cast<std::ptrdiff_t>(lattice_.index(-1, row_begin));
    const auto end = static_cast<std::ptrdiff_t>(lattice_.index(-1, row_end));
    std::fill(fx.begin() + first, fx.begin() + end, 0.0);
    std::fill(fy.begin() + first, fy.begin() + end, 0.0);
#pragma omp barrier
    if (master) lap(times_.stencils);
    ibm::spread(stencils_, forces_, {fx.data(), fy.data(), lattice_}, row_begin, row_end);
  });
  lap(times_.spreading);

  fluid_.step();  // step 3
  lap(times_.fluid);

  // Step 4. The guards are checked after the loop (no throw inside a parallel region).
  const ibm::ConstFieldRef u{fluid_.velocity_x().data(), fluid_.velocity_y().data(), lattice_};
  const double width = fluid_.ny();
  const bool walls = walls_.has_value();
  const bool failed = parallel::on_each_thread_any([&] {
    const auto [lo, hi] = thread_share(nodes.size());
    const std::span<Vec2> v = std::span(velocities_).subspan(lo, hi - lo);
    ibm::interpolate(std::span(stencils_).subspan(lo, hi - lo), u, v);
    std::size_t bad = 0;  // a count, not a bool: GCC vectorises this reduction
#pragma omp simd reduction(+ : bad)
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 r = nodes[lo + k] + v[k];
      nodes[lo + k] = r;
      bad += static_cast<std::size_t>(too_fast(v[k]) | (walls & outside(r, width)));
    }
    return bad > 0;
  });
  if (failed) report_failure();
  lap(times_.interpolation);

  mark_interior();  // step 5
  lap(times_.interior);
  ++times_.steps;
}

void Suspension::report_failure() const {
  // The first offending node in storage order.
  std::size_t k = 0;
  const double width = fluid_.ny();
  while (k + 1 < velocities_.size() && !too_fast(velocities_[k]) &&
         !(walls_ && outside(cells_.nodes()[k], width)))
    ++k;
  const Vec2 r = cells_.nodes()[k];
  const Vec2 v = velocities_[k];
  const std::size_t cell = k / cells_.nodes_per_cell(), node = k % cells_.nodes_per_cell();
  if (too_fast(v))
    throw StepFailure(fmt::format(
        "cell {} node {} moved {:.3g} lattice units in one step (limit {}) near ({:.4g}, "
        "{:.4g}): forces too strong for the fluid to follow (raise the resolution, or lower "
        "flow.reynolds: stiff membranes and strong adhesion need smaller lattice time steps)",
        cell, node, membrane::norm(v), max_node_step, r.x, r.y));
  throw StepFailure(fmt::format(
      "cell {} node {} crossed the wall y = {} (now at y = {:.4g}): wall repulsion too weak for "
      "this flow",
      cell, node, r.y < width / 2 ? 0.0 : width, r.y));
}

SuspensionState Suspension::state() const {
  SuspensionState s{fluid_.state(), {cells_.nodes().begin(), cells_.nodes().end()}, velocities_, {}, 0};
  if (neighbours_) {
    s.pair_reference.assign(neighbours_->reference().begin(), neighbours_->reference().end());
    s.pair_builds = neighbours_->builds();
  }
  return s;
}

void Suspension::restore(const SuspensionState& s) {
  const std::size_t n = cells_.nodes().size();
  if (s.nodes.size() != n || s.node_velocities.size() != n ||
      (s.pair_builds > 0 && s.pair_reference.size() != n) || (s.pair_builds > 0 && !neighbours_))
    throw std::invalid_argument("suspension state of another scene (cell or node counts differ)");
  fluid_.restore(s.fluid);
  std::copy(s.nodes.begin(), s.nodes.end(), cells_.nodes().begin());
  velocities_ = s.node_velocities;
  if (neighbours_) neighbours_->restore(s.pair_reference, cells_.nodes_per_cell(), s.pair_builds);
  mark_interior();
}

ShapeDrift Suspension::shape_drift() const {
  ShapeDrift d;
  const membrane::MembraneModel& m = coupling_.membrane;
  const double rest_perimeter = m.rest_length * static_cast<double>(cells_.nodes_per_cell());
  for (std::size_t c = 0; c < cells_.count(); ++c) {
    const double a = std::abs(membrane::area(cells_.cell(c)) - m.rest_area) / m.rest_area;
    const double p =
        std::abs(membrane::perimeter(cells_.cell(c)) - rest_perimeter) / rest_perimeter;
    if (a > d.area) d = {a, d.perimeter, c, d.worst_perimeter_cell};
    if (p > d.perimeter) d = {d.area, p, d.worst_area_cell, c};
  }
  return d;
}

}  // namespace rbc::suspension
