#include "membrane/membrane_model.hpp"

#include "membrane/cell_geometry.hpp"

namespace rbc::membrane {

MembraneEnergy membrane_energy(const MembraneModel& m, std::span<const Vec2> r) {
  const std::size_t n = r.size();
  MembraneEnergy e;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = r[i] - r[(i + n - 1) % n];
    const Vec2 b = r[(i + 1) % n] - r[i];
    const double strain = (norm(b) - m.rest_length) / m.rest_length;
    e.stretching += 0.5 * m.stretching * strain * strain;
    const double t = half_angle_tangent(a, b);
    e.bending += 0.5 * m.bending * t * t;
  }
  const double ds = (area(r) - m.rest_area) / m.rest_area;
  e.area = 0.5 * m.area * ds * ds;
  return e;
}

void add_membrane_forces(const MembraneModel& m, std::span<const Vec2> r, std::span<Vec2> f) {
  const std::size_t n = r.size();
  const double inv_l0_sq = 1.0 / (m.rest_length * m.rest_length);
  // Area: dE_s/dr_i = k_s (s - s0)/s0^2 ds/dr_i with ds/dr_i = (y_{i+1} - y_{i-1}, x_{i-1} - x_{i+1})/2.
  const double pressure = -m.area * (area(r) - m.rest_area) / (m.rest_area * m.rest_area);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const std::size_t next = (i + 1) % n;
    const Vec2 a = r[i] - r[prev];  // incoming edge
    const Vec2 b = r[next] - r[i];  // outgoing edge
    const double la = norm(a);
    const double lb = norm(b);

    // Stretching of edge b = (i, next): dE/db = k_l (l - l0)/l0^2 b/|b|.
    const Vec2 pull = (m.stretching * (lb - m.rest_length) * inv_l0_sq / lb) * b;
    f[i] += pull;
    f[next] -= pull;

    f[i] += 0.5 * pressure * Vec2{r[next].y - r[prev].y, r[prev].x - r[next].x};

    // Bending at node i: t = c/d, c = a x b, d = |a||b| + a.b,
    // dt/da = (dc/da d - c dd/da)/d^2, dc/da = (b_y, -b_x), dd/da = |b| a/|a| + b,
    // and likewise for b; a = r_i - r_prev, b = r_next - r_i.
    const double c = cross(a, b);
    const double d = la * lb + dot(a, b);
    const double t = c / d;
    const double g = m.bending * t / (d * d);  // dE/dt / d^2
    const Vec2 dE_da = g * (d * Vec2{b.y, -b.x} - c * ((lb / la) * a + b));
    const Vec2 dE_db = g * (d * Vec2{-a.y, a.x} - c * ((la / lb) * b + a));
    f[i] -= dE_da - dE_db;
    f[prev] += dE_da;
    f[next] -= dE_db;
  }
}

}  // namespace rbc::membrane
