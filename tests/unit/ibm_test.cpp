// Immersed-boundary kernels and stencils (weights, exactness on linear fields, conservation of
// force and torque, adjointness, walls) and the inside/outside fill against exact geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "ibm/interior.hpp"
#include "ibm/kernel.hpp"
#include "ibm/stencil.hpp"
#include "membrane/cell_shape.hpp"

namespace rbc::ibm {
namespace {

using membrane::Vec2;

const Kernel kernels[] = {Kernel::peskin2, Kernel::peskin3, Kernel::peskin4};
const LatticeShape lattice{24, 20};

std::vector<Vec2> random_points(unsigned seed, int n, double y_lo, double y_hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.0, lattice.nx), y(y_lo, y_hi);
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (Vec2& v : p) v = {x(rng), y(rng)};
  return p;
}

struct Field {
  std::vector<double> x, y;
  Field() : x(static_cast<std::size_t>((lattice.nx + 2) * (lattice.ny + 2)), 0.0), y(x) {}
  FieldRef ref() { return {x.data(), y.data(), lattice}; }
  ConstFieldRef cref() const { return {x.data(), y.data(), lattice}; }
};

TEST(Kernel, OneDimensionalMomentsAndSupport) {
  for (const Kernel k : kernels) {
    EXPECT_EQ(weight(k, support(k)), 0.0);
    EXPECT_NEAR(weight(k, support(k) - 1e-9), 0.0, 1e-4);
    for (double x = 0.0; x < 1.0; x += 0.0625) {
      double sum = 0.0, first = 0.0, even = 0.0;
      for (int j = -4; j <= 4; ++j) {
        const double w = weight(k, x - j);
        sum += w;
        first += (j - x) * w;
        even += (j % 2 == 0) ? w : 0.0;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << to_string(k) << " at " << x;
      EXPECT_NEAR(first, 0.0, 1e-14) << to_string(k) << " at " << x;
      // Peskin's even-odd condition (no checkerboard decoupling) holds for the 4-point kernel.
      if (k == Kernel::peskin4) {
        EXPECT_NEAR(even, 0.5, 1e-14) << x;
      }
    }
  }
  for (double t = 0.0; t < 1.0; t += 0.03125) {  // the fast path equals the definition
    double w[4];
    peskin4_weights(t, w);
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(w[j], weight(Kernel::peskin4, j - 1 - t), 1e-15) << t;
  }
  EXPECT_EQ(parse_kernel("peskin3"), Kernel::peskin3);
  EXPECT_THROW(parse_kernel("gauss"), std::invalid_argument);
}

TEST(Stencil, WeightsSumToOneAndLinearFieldsAreInterpolatedExactly) {
  for (const Kernel k : kernels) {
    Field u;
    for (int y = 0; y < lattice.ny; ++y)
      for (int x = 0; x < lattice.nx; ++x) {
        u.x[lattice.index(x, y)] = 0.3 + 0.02 * (x + 0.5) - 0.05 * (y + 0.5);
        u.y[lattice.index(x, y)] = -0.1 + 0.04 * (x + 0.5) + 0.01 * (y + 0.5);
      }
    // Away from the walls and from the periodic edge, where the field above is not linear.
    for (const Vec2 p : random_points(3, 200, 3.0, lattice.ny - 3.0)) {
      if (p.x < 3.0 || p.x > lattice.nx - 3.0) continue;
      const Stencil s = make_stencil(k, p, lattice);
      double sum = 0.0;
      for (std::size_t b = 0; b < 4; ++b)
        for (std::size_t a = 0; a < 4; ++a) sum += s.wx[a] * s.wy[b];  // unused entries are 0
      EXPECT_NEAR(sum, 1.0, 1e-14);
      const Vec2 v = interpolate(s, u.cref());
      EXPECT_NEAR(v.x, 0.3 + 0.02 * p.x - 0.05 * p.y, 1e-14) << to_string(k);
      EXPECT_NEAR(v.y, -0.1 + 0.04 * p.x + 0.01 * p.y, 1e-14) << to_string(k);
    }
  }
}

TEST(Stencil, SpreadingConservesForceAndTorque) {
  for (const Kernel k : kernels) {
    const std::vector<Vec2> points = random_points(5, 50, 3.0, lattice.ny - 3.0);
    Field f;
    Vec2 total;
    double torque = 0.0;
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Vec2 p{std::clamp(points[m].x, 3.0, lattice.nx - 3.0), points[m].y};
      const Vec2 force{std::sin(1.0 * static_cast<double>(m)), std::cos(2.0 * static_cast<double>(m))};
      spread(make_stencil(k, p, lattice), force, f.ref());
      total += force;
      torque += cross(p, force);
    }
    Vec2 grid_total;
    double grid_torque = 0.0;
    for (int y = 0; y < lattice.ny; ++y)
      for (int x = 0; x < lattice.nx; ++x) {
        const Vec2 F{f.x[lattice.index(x, y)], f.y[lattice.index(x, y)]};
        grid_total += F;
        grid_torque += cross(Vec2{x + 0.5, y + 0.5}, F);
      }
    EXPECT_NEAR(grid_total.x, total.x, 1e-12) << to_string(k);
    EXPECT_NEAR(grid_total.y, total.y, 1e-12) << to_string(k);
    EXPECT_NEAR(grid_torque, torque, 1e-11) << to_string(k);
  }
}

// sum_x F(x).u(x) = sum_m f_m.U_m for any u and f, including nodes across the periodic edge
// and next to the walls (where both operations drop the same out-of-wall weights).
TEST(Stencil, SpreadingAndInterpolationAreAdjoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (const Kernel k : kernels) {
    Field u, F;
    for (double& v : u.x) v = value(rng);
    for (double& v : u.y) v = value(rng);
    double nodes_side = 0.0;
    for (const Vec2 p : random_points(13, 60, 0.2, lattice.ny - 0.2)) {
      const Stencil s = make_stencil(k, p, lattice);
      const Vec2 f{value(rng), value(rng)};
      spread(s, f, F.ref());
      nodes_side += dot(f, interpolate(s, u.cref()));
    }
    double lattice_side = 0.0;
    for (std::size_t n = 0; n < u.x.size(); ++n) lattice_side += F.x[n] * u.x[n] + F.y[n] * u.y[n];
    EXPECT_NEAR(lattice_side, nodes_side, 1e-12) << to_string(k);
  }
}

// Spreading next to the walls and across the periodic edge writes fluid nodes only (the ghost
// layer stays zero) and keeps every weight whose node is in the fluid; interpolation reads
// the same nodes (a field that is 1 in the fluid and NaN in the ghosts interpolates to the
// sum of the kept weights).
TEST(Stencil, NeverReachesPastTheWallsOrOutsideTheColumns) {
  for (const Kernel k : kernels)
    for (const Vec2 p : {Vec2{0.1, 0.05}, Vec2{23.9, 19.95}, Vec2{12.0, 1.2}, Vec2{-0.3, 10.0},
                         Vec2{24.0 * 417 + 0.2, 10.0}, Vec2{-24.0 * 3 - 1.9, 18.7}}) {
      const Stencil s = make_stencil(k, p, lattice);
      EXPECT_EQ(s.width, width(k));
      Field f, ones;
      spread(s, {1.0, 0.0}, f.ref());
      double kept = 0.0;
      for (std::size_t b = 0; b < 4; ++b)
        if (const int j = s.row + static_cast<int>(b); j >= 0 && j < lattice.ny)
          for (std::size_t a = 0; a < 4; ++a) kept += s.wx[a] * s.wy[b];
      double spread_total = 0.0;
      for (int y = -1; y <= lattice.ny; ++y)
        for (int x = -1; x <= lattice.nx; ++x) {
          const double v = f.x[lattice.index(x, y)];
          const bool fluid = x >= 0 && x < lattice.nx && y >= 0 && y < lattice.ny;
          if (!fluid) {
            EXPECT_EQ(v, 0.0) << "ghost (" << x << ", " << y << ") written";
          }
          spread_total += v;
          ones.x[lattice.index(x, y)] = fluid ? 1.0 : std::nan("");
        }
      EXPECT_NEAR(spread_total, kept, 1e-14) << to_string(k) << " at " << p.x << ", " << p.y;
      EXPECT_NEAR(interpolate(s, ones.cref()).x, kept, 1e-14) << to_string(k);
      if (p.y > 3.0 && p.y < lattice.ny - 3.0) {
        EXPECT_NEAR(kept, 1.0, 1e-14);
      }
    }
}

// The bulk spreading (nodes visited as interleaved thirds, by bands of rows as the threads do)
// adds every node's force once: the same field as spreading node by node, for node counts of
// every remainder modulo 3, with nodes beside the walls and across the periodic edge.
TEST(Stencil, BulkSpreadingByBandsAddsEveryNodeOnce) {
  for (const int count : {57, 58, 59, 2}) {
    std::vector<Vec2> points = random_points(23 + static_cast<unsigned>(count), count, 0.1,
                                             lattice.ny - 0.1);
    points.front() = {lattice.nx - 0.7, 0.4};
    points.back() = {0.2, lattice.ny - 1.1};
    std::vector<Stencil> stencils(points.size());
    make_stencils(Kernel::peskin4, points, lattice, stencils);
    std::vector<Vec2> forces;
    for (std::size_t m = 0; m < points.size(); ++m)
      forces.push_back({std::sin(1.0 + static_cast<double>(m)), std::cos(3.0 * static_cast<double>(m))});
    Field one_by_one, banded;
    for (std::size_t m = 0; m < points.size(); ++m) spread(stencils[m], forces[m], one_by_one.ref());
    for (const auto& [lo, hi] : {std::pair{0, 7}, std::pair{7, 8}, std::pair{8, lattice.ny}})
      spread(stencils, forces, banded.ref(), lo, hi);
    for (std::size_t n = 0; n < banded.x.size(); ++n) {
      EXPECT_NEAR(banded.x[n], one_by_one.x[n], 1e-15) << count << " entry " << n;
      EXPECT_NEAR(banded.y[n], one_by_one.y[n], 1e-15) << count << " entry " << n;
    }
  }
}

// The bulk builder (vectorised over blocks of nodes) gives make_stencil's stencils: the same
// nodes bit for bit and the same weights to round-off, for points anywhere along the unwrapped
// channel, on columns that are multiples of nx, and beside the walls.
TEST(Stencil, BulkBuilderMatchesOneNodeAtATime) {
  std::vector<Vec2> points = random_points(17, 150, 0.05, lattice.ny - 0.05);
  for (std::size_t m = 0; m < points.size(); ++m)
    points[m].x += lattice.nx * (static_cast<double>(m % 7) * 613.0 - 2000.0);
  for (const double x : {0.0, 1.5, 25.5, 24.0 * 1000 + 1.5, -24.0 * 5 + 1.5, -0.5})
    points.push_back({x, 10.0});
  // First columns at multiples of nx, where x0/nx rounds below the integer for nx = 49 (x0 > 0)
  // and nx = 75 (x0 < -19000).
  for (int m = -300; m <= 300; ++m) {
    points.push_back({49.0 * m + 1.5, 10.0});
    points.push_back({75.0 * (m - 300) + 1.5, 10.0});
  }
  for (const LatticeShape shape : {lattice, LatticeShape{49, 20}, LatticeShape{75, 20}})
    for (const Kernel k : kernels) {
      std::vector<Stencil> bulk(points.size());
      make_stencils(k, points, shape, bulk);
      for (std::size_t m = 0; m < points.size(); ++m) {
        const Stencil one = make_stencil(k, points[m], shape);
        ASSERT_EQ(bulk[m].column, one.column) << shape.nx << " " << points[m].x;
        EXPECT_EQ(bulk[m].row, one.row) << m;
        EXPECT_EQ(bulk[m].width, one.width);
        EXPECT_EQ(bulk[m].simple, one.simple) << m;
        EXPECT_EQ(bulk[m].first, one.first) << m;
        for (std::size_t a = 0; a < 4; ++a) {
          EXPECT_NEAR(bulk[m].wx[a], one.wx[a], 1e-15) << m;
          EXPECT_NEAR(bulk[m].wy[a], one.wy[a], 1e-15) << m;
        }
      }
    }
}

// Inside/outside fill against exact geometry: circles and ellipses (finely resolved polygons)
// at sub-lattice offsets; lattice nodes within 1e-3 of the curve are not judged.
TEST(Interior, MatchesExactCirclesAndEllipsesAtSubLatticeOffsets) {
  const LatticeShape big{64, 48};
  std::vector<std::vector<double>> scratch;
  for (const double dx : {0.0, 0.13, 0.5, 0.77})
    for (const auto& [a, b] : {std::pair{7.3, 7.3}, std::pair{10.2, 4.1}, std::pair{3.0, 9.5}}) {
      const Vec2 c{30.0 + dx, 20.0 + 0.61 * dx};
      std::vector<Vec2> r = membrane::ellipse(a, b, 4000);
      for (Vec2& p : r) p += c;
      std::set<std::pair<int, int>> found;
      for_each_inside(std::span<const Vec2>(r), big, scratch,
                      [&](int x, int y) { EXPECT_TRUE(found.emplace(x, y).second); });
      int exact = 0, mismatch = 0;
      for (int y = 0; y < big.ny; ++y)
        for (int x = 0; x < big.nx; ++x) {
          const double q = std::pow((x + 0.5 - c.x) / a, 2) + std::pow((y + 0.5 - c.y) / b, 2);
          if (std::abs(q - 1.0) < 1e-3) continue;
          exact += q < 1.0;
          mismatch += (q < 1.0) != found.contains({x, y});
        }
      EXPECT_EQ(mismatch, 0) << a << " x " << b << " offset " << dx;
      EXPECT_NEAR(static_cast<double>(found.size()), std::numbers::pi * a * b, 2.0 * (a + b));
      EXPECT_GT(exact, 0);
    }
}

TEST(Interior, WrapsAcrossThePeriodicEdgeAndResetsTheOldInterior) {
  const LatticeShape big{40, 30};
  std::vector<Vec2> r = membrane::ellipse(5.0, 5.0, 200);
  for (Vec2& p : r) p += Vec2{1.0, 15.0};  // straddles x = 0
  std::vector<double> tau(static_cast<std::size_t>((big.nx + 2) * (big.ny + 2)), 1.0);
  InteriorMap map(big, 5.5, 1.0);
  map.update(std::vector{std::span<const Vec2>(r)}, tau);
  int left = 0, right = 0;
  for (const auto& [first, end] : map.inside())
    for (std::size_t n = first; n < end; ++n) {
      EXPECT_EQ(tau[n], 5.5);
      const int column = static_cast<int>(n) % (big.nx + 2) - 1;
      (column < 20 ? left : right) += 1;
    }
  EXPECT_GT(right, 10);  // the part beyond x = 0 landed at the far end
  EXPECT_GT(left, 10);
  for (Vec2& p : r) p += Vec2{18.0, 0.0};
  map.update(std::vector{std::span<const Vec2>(r)}, tau);
  std::size_t marked = 0;
  for (const double t : tau) marked += t == 5.5;
  EXPECT_EQ(marked, map.count());  // the old interior went back to tau_out
}

}  // namespace
}  // namespace rbc::ibm
