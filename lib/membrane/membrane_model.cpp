#include "membrane/membrane_model.hpp"

#include <cmath>
#include <vector>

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
  // Three branch-free passes over per-thread scratch that the compiler vectorises (the direct
  // loop over nodes, scattering into f[prev] and f[next] through modulo indices, does not;
  // docs/performance.md). Edge k runs from node k to node k + 1; every per-edge and per-node
  // array holds entry k at index k + 1, with the periodic copies at 0 and n + 1, so that node k
  // reads its incoming edge at k and its outgoing edge at k + 1.
  thread_local std::vector<double> scratch;
  scratch.resize(11 * (n + 2));
  double* const qx = scratch.data();  // positions relative to node 0 (index k: node k; n: node 0
  double* const qy = qx + (n + 2);    // again): unwrapped x grows along the channel, and the
  double* const ex = qy + (n + 2);    // area's cross products of absolute positions would cancel
  double* const ey = ex + (n + 2);
  double* const len = ey + (n + 2);
  double* const px = len + (n + 2);  // stretching pull of each edge
  double* const py = px + (n + 2);
  double* const ax = py + (n + 2);  // bending: dE/da and dE/db at each node
  double* const ay = ax + (n + 2);
  double* const bx = ay + (n + 2);
  double* const by = bx + (n + 2);

  for (std::size_t k = 0; k < n; ++k) {
    qx[k] = r[k].x - r[0].x;
    qy[k] = r[k].y - r[0].y;
  }
  qx[n] = 0.0;
  qy[n] = 0.0;

  // Pass 1, edges: length, stretching pull dE/de = k_l (l - l0)/l0^2 e/|e|, and the area
  // s = (1/2) sum_k q_k x e_k.
  const double pull_scale = m.stretching / (m.rest_length * m.rest_length);
  double twice_area = 0.0;
#pragma omp simd reduction(+ : twice_area)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = qx[k + 1] - qx[k], dy = qy[k + 1] - qy[k];
    const double l = std::sqrt(dx * dx + dy * dy);
    const double s = pull_scale * (l - m.rest_length) / l;
    ex[k + 1] = dx;
    ey[k + 1] = dy;
    len[k + 1] = l;
    px[k + 1] = s * dx;
    py[k + 1] = s * dy;
    twice_area += qx[k] * dy - qy[k] * dx;
  }
  for (double* e : {ex, ey, len, px, py}) {
    e[0] = e[n];
    e[n + 1] = e[1];
  }

  // Pass 2, bending at node k with incoming edge a and outgoing edge b: t = c/d, c = a x b,
  // d = |a||b| + a.b, dt/da = (dc/da d - c dd/da)/d^2 with dc/da = (b_y, -b_x),
  // dd/da = |b| a/|a| + b, and likewise for b.
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    const double ux = ex[k], uy = ey[k], vx = ex[k + 1], vy = ey[k + 1];
    const double la = len[k], lb = len[k + 1];
    const double c = ux * vy - uy * vx;
    const double d = la * lb + ux * vx + uy * vy;
    const double g = m.bending * c / (d * d * d);  // dE/dt / d^2 with t = c/d
    const double ra = lb / la, rb = la / lb;
    ax[k + 1] = g * (d * vy - c * (ra * ux + vx));
    ay[k + 1] = g * (-d * vx - c * (ra * uy + vy));
    bx[k + 1] = g * (-d * uy - c * (rb * vx + ux));
    by[k + 1] = g * (d * ux - c * (rb * vy + uy));
  }
  for (double* e : {ax, ay, bx, by}) {
    e[0] = e[n];
    e[n + 1] = e[1];
  }

  // Pass 3, node k: the pulls of its two edges, the bending terms of itself and its two
  // neighbours (f_k -= dE_k/da - dE_k/db, f_{k-1} += dE_k/da, f_{k+1} -= dE_k/db), and the
  // area term k_s (s - s0)/s0^2 ds/dr_k with ds/dr_k = (y_{k+1} - y_{k-1}, x_{k-1} - x_{k+1})/2.
  const double half_pressure =
      -0.5 * m.area * (0.5 * twice_area - m.rest_area) / (m.rest_area * m.rest_area);
#pragma omp simd
  for (std::size_t k = 0; k < n; ++k) {
    f[k].x += px[k + 1] - px[k] - ax[k + 1] + bx[k + 1] + ax[k + 2] - bx[k] +
              half_pressure * (ey[k + 1] + ey[k]);
    f[k].y += py[k + 1] - py[k] - ay[k + 1] + by[k + 1] + ay[k + 2] - by[k] -
              half_pressure * (ex[k + 1] + ex[k]);
  }
}

}  // namespace rbc::membrane
