#include "fluid/fluid.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "fluid/boundaries.hpp"
#include "parallel/team.hpp"

namespace rbc::fluid {

Collision parse_collision(std::string_view name) {
  if (name == "bgk") return Collision::bgk;
  if (name == "trt") return Collision::trt;
  throw std::invalid_argument("collision must be \"bgk\" or \"trt\", not \"" + std::string(name) +
                              "\"");
}

std::string_view to_string(Collision c) { return c == Collision::bgk ? "bgk" : "trt"; }

namespace {
const FluidConfig& checked(const FluidConfig& c) {
  if (c.nx < 1 || c.ny < 1) throw std::invalid_argument("lattice must be at least 1 x 1");
  if (!(c.tau > 0.5)) throw std::invalid_argument("relaxation time must exceed 1/2");
  if (!std::isfinite(c.force_x) || !std::isfinite(c.force_y))
    throw std::invalid_argument("body force must be finite");
  return c;
}
}  // namespace

Fluid::Fluid(const FluidConfig& config)
    : config_(checked(config)), current_(config.nx, config.ny), next_(config.nx, config.ny) {
  initialise([](int, int) { return Moments{1.0, 0.0, 0.0}; });
}

void Fluid::allocate_force_fields() {
  if (!force_x_.empty()) return;
  for (std::vector<double>* v : {&force_x_, &force_y_, &velocity_x_, &velocity_y_})
    v->assign(current_.size(), 0.0);
}

std::span<double> Fluid::force_x() {
  allocate_force_fields();
  return force_x_;
}

std::span<double> Fluid::force_y() {
  allocate_force_fields();
  return force_y_;
}

std::span<double> Fluid::tau() {
  if (tau_.empty()) tau_.assign(current_.size(), config_.tau);
  return tau_;
}

void Fluid::drop_tau_field() { std::vector<double>().swap(tau_); }

void Fluid::step() {
  const bool forced = !force_x_.empty();
  const NodeFields fields{forced ? force_x_.data() : nullptr, forced ? force_y_.data() : nullptr,
                          tau_.empty() ? nullptr : tau_.data(),
                          forced ? velocity_x_.data() : nullptr,
                          forced ? velocity_y_.data() : nullptr};
  const int ny = config_.ny;
  // Each thread takes one contiguous band of rows, so a given thread count always splits the
  // lattice the same way (and results are bitwise reproducible).
  parallel::on_each_thread([&] {
    const int t = omp_get_thread_num();
    const int n = omp_get_num_threads();
    collide_stream(current_, next_, config_, fields, ny * t / n, ny * (t + 1) / n);
  });
  std::swap(current_, next_);
  refresh_ghosts();
}

void Fluid::refresh_ghosts() { fill_ghosts(current_, config_); }

FluidState Fluid::state() const {
  const Stored* first = current_.data(0);
  return {std::vector<double>(first, first + d2q9::Q * current_.size()), force_x_, force_y_,
          velocity_x_, velocity_y_};
}

void Fluid::restore(const FluidState& s) {
  // Force fields exist in both or in neither (a coupled fluid allocates them at construction).
  const std::size_t fields = force_x_.empty() ? 0 : current_.size();
  if (s.populations.size() != d2q9::Q * current_.size() || s.force_y.size() != fields ||
      s.velocity_x.size() != fields || s.velocity_y.size() != fields ||
      s.force_x.size() != fields)
    throw std::invalid_argument("fluid state of another lattice");
  Stored* first = current_.data(0);
  for (std::size_t k = 0; k < s.populations.size(); ++k)
    first[k] = static_cast<Stored>(s.populations[k]);
  force_x_ = s.force_x;
  force_y_ = s.force_y;
  velocity_x_ = s.velocity_x;
  velocity_y_ = s.velocity_y;
}

double Fluid::node_force_x(int x, int y) const {
  return config_.force_x + (force_x_.empty() ? 0.0 : force_x_[node(x, y)]);
}

double Fluid::node_force_y(int x, int y) const {
  return config_.force_y + (force_y_.empty() ? 0.0 : force_y_[node(x, y)]);
}

Moments Fluid::moments(int x, int y) const {
  double rho = 0.0;
  double jx = 0.0;
  double jy = 0.0;
  for (std::size_t i = 0; i < d2q9::Q; ++i) {
    const double f = current_.pulled(i, x, y);
    rho += f;
    jx += f * d2q9::cx[i];
    jy += f * d2q9::cy[i];
  }
  return {rho, (jx + 0.5 * node_force_x(x, y)) / rho, (jy + 0.5 * node_force_y(x, y)) / rho};
}

double Fluid::mass() const {
  double m = 0.0;
  for (int y = 0; y < ny(); ++y)
    for (int x = 0; x < nx(); ++x)
      for (std::size_t i = 0; i < d2q9::Q; ++i) m += current_.pulled(i, x, y);
  return m;
}

}  // namespace rbc::fluid
