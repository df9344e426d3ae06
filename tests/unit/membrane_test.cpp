// Membrane model: analytic forces against finite differences of the energy, the continuum
// bending modulus kappa = k_b l0 / 4, and the construction of cells at a given reduced area.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "contact/wall_repulsion.hpp"
#include "membrane/cell_geometry.hpp"
#include "membrane/cell_shape.hpp"
#include "membrane/membrane_model.hpp"

namespace rbc::membrane {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<Vec2> perturbed_cell(unsigned seed, int n = 48) {
  std::vector<Vec2> r = reduced_area_cell(0.65, 8.0, n, {20.0, 15.0}, 0.3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);  // in units of l0 ~ 1
  for (Vec2& p : r) p += Vec2{jitter(rng), jitter(rng)};
  return r;
}

MembraneModel model(double kl, double ks, double kb) {
  return {kl, ks, kb, 1.05, 0.9 * pi * 64.0};  // rest state away from the shape: all terms act
}

// Largest |f_analytic - f_fd| over all components, relative to the largest force component.
double force_error(const MembraneModel& m, std::vector<Vec2> r) {
  std::vector<Vec2> f(r.size());
  add_membrane_forces(m, r, f);
  const double h = 1e-5;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i)
    for (double Vec2::*axis : {&Vec2::x, &Vec2::y}) {
      const double keep = r[i].*axis;
      r[i].*axis = keep + h;
      const double up = membrane_energy(m, r).total();
      r[i].*axis = keep - h;
      const double down = membrane_energy(m, r).total();
      r[i].*axis = keep;
      worst = std::max(worst, std::abs(f[i].*axis + (up - down) / (2 * h)));
      scale = std::max(scale, std::abs(f[i].*axis));
    }
  return worst / scale;
}

TEST(MembraneForces, EachTermMatchesFiniteDifferenceOfItsEnergy) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<Vec2> r = perturbed_cell(seed);
    EXPECT_LT(force_error(model(0.3, 0, 0), r), 1e-6) << "stretching, seed " << seed;
    EXPECT_LT(force_error(model(0, 2.0, 0), r), 1e-6) << "area, seed " << seed;
    EXPECT_LT(force_error(model(0, 0, 0.05), r), 1e-6) << "bending, seed " << seed;
    EXPECT_LT(force_error(model(0.3, 2.0, 0.05), r), 1e-6) << "all, seed " << seed;
  }
}

TEST(MembraneForces, InternalForcesCarryNoNetForceOrTorque) {
  const std::vector<Vec2> r = perturbed_cell(7);
  std::vector<Vec2> f(r.size());
  add_membrane_forces(model(0.3, 2.0, 0.05), r, f);
  Vec2 total;
  double torque = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    total += f[i];
    torque += cross(r[i], f[i]);
    scale = std::max(scale, norm(f[i]));
  }
  const double n = static_cast<double>(r.size());
  EXPECT_LT(norm(total), 1e-13 * scale * n);
  EXPECT_LT(std::abs(torque), 1e-12 * scale * n * 30.0);
}

// Unwrapped x grows along the channel (a cell advects ~10^4 lattice units in a long run): the
// forces must not lose digits with the distance travelled.
TEST(MembraneForces, DoNotDependOnHowFarTheCellHasTravelled) {
  const std::vector<Vec2> r = perturbed_cell(3);
  std::vector<Vec2> far = r;
  for (Vec2& p : far) p.x += 2.0e4;
  const MembraneModel m = model(0.3, 2.0, 0.05);
  std::vector<Vec2> f(r.size()), g(r.size());
  add_membrane_forces(m, r, f);
  add_membrane_forces(m, far, g);
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    worst = std::max(worst, norm(f[i] - g[i]));
    scale = std::max(scale, norm(f[i]));
  }
  EXPECT_LT(worst, 1e-10 * scale);
}

TEST(MembraneForces, RestShapeOfStretchingAndAreaIsForceFree) {
  const std::vector<Vec2> r = ellipse(5.0, 5.0, 40);  // regular polygon
  const MembraneModel m{1.0, 1.0, 0.0, perimeter(r) / 40.0, area(r)};
  std::vector<Vec2> f(r.size());
  add_membrane_forces(m, r, f);
  for (const Vec2& v : f) EXPECT_LT(norm(v), 1e-12);
}

TEST(WallRepulsion, ForceIsMinusTheEnergyGradientAndVanishesBeyondRange) {
  const contact::WallRepulsion w{30.0, 2.0, 0.01};
  const double h = 1e-6;
  for (const double y : {0.1, 0.7, 1.3, 1.99, 28.5, 29.9}) {
    const double fd = -(w.energy({3.0, y + h}) - w.energy({3.0, y - h})) / (2 * h);
    EXPECT_NEAR(w.force({3.0, y}).y, fd, 1e-8 * w.strength) << y;
  }
  EXPECT_EQ(w.force({3.0, 2.0}).y, 0.0);
  EXPECT_EQ(w.force({3.0, 15.0}).y, 0.0);
  EXPECT_GT(w.force({3.0, 0.5}).y, 0.0);
  EXPECT_LT(w.force({3.0, 29.5}).y, 0.0);
  EXPECT_DOUBLE_EQ(w.force({3.0, 0.0}).y, w.strength);
}

// kappa = k_b l0 / 4: an N-gon inscribed in a circle of radius R (l0 its edge) has
// E_b = (k_b/2) N tan^2(pi/N) -> pi kappa / R, with a relative error ~ (5/6)(pi/N)^2.
TEST(BendingModulus, CircleEnergyConvergesToPiKappaOverRAtSecondOrder) {
  const double kappa = 0.37, radius = 6.5;
  double previous_error = 0.0;
  for (const int n : {16, 32, 64, 128, 256}) {
    const std::vector<Vec2> r = ellipse(radius, radius, n);
    const double l0 = perimeter(r) / n;
    const MembraneModel m{0.0, 0.0, 4.0 * kappa / l0, l0, area(r)};
    const double error = membrane_energy(m, r).bending / (pi * kappa / radius) - 1.0;
    EXPECT_GT(error, 0.0);
    EXPECT_NEAR(error, 5.0 / 6.0 * (pi / n) * (pi / n), 0.05 * error) << n;
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.1) << n;
    }
    previous_error = error;
  }
}

TEST(CellShape, PolygonHasExactReducedAreaAreaAndCentroid) {
  for (const int n : {30, 50, 80}) {
    const std::vector<Vec2> r = reduced_area_cell(0.65, 8.0, n, {12.5, 7.25}, 0.0);
    EXPECT_NEAR(reduced_area(r), 0.65, 1e-11) << n;
    EXPECT_NEAR(area(r), pi * 64.0, 1e-9) << n;
    const Vec2 c = centroid(r);
    EXPECT_NEAR(c.x, 12.5, 1e-9);
    EXPECT_NEAR(c.y, 7.25, 1e-9);
    // All edges equal: the cell starts free of stretching energy.
    const double l0 = perimeter(r) / n;
    for (std::size_t i = 0; i < r.size(); ++i)
      EXPECT_NEAR(norm(r[(i + 1) % r.size()] - r[i]), l0, 1e-9 * l0);
    EXPECT_GT(area(r), 0.0) << "counter-clockwise";
  }
  EXPECT_THROW(reduced_area_cell(1.0, 8.0, 40, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(reduced_area_cell(0.999, 8.0, 12, {}, 0.0), std::invalid_argument);
}

TEST(CellGeometry, SquareAndRotatedEllipse) {
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(area(square), 4.0);
  EXPECT_DOUBLE_EQ(perimeter(square), 8.0);
  EXPECT_DOUBLE_EQ(centroid(square).x, 1.0);
  EXPECT_DOUBLE_EQ(centroid(square).y, 1.0);
  EXPECT_NEAR(orientation(square).moment_ratio, 1.0, 1e-12);
  for (const double angle : {-1.2, -0.4, 0.0, 0.7, 1.5}) {
    const std::vector<Vec2> r = reduced_area_cell(0.65, 8.0, 120, {100.0, -3.0}, angle);
    const Orientation o = orientation(r);
    EXPECT_NEAR(o.angle, angle, 1e-12) << angle;
    EXPECT_GT(o.moment_ratio, 2.0);
  }
}

TEST(CellGeometry, UnwrappedAngleFollowsATumblingAxis) {
  double unwrapped = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double true_angle = 0.1 * k;  // turns through several pi
    const double modulo = true_angle - pi * std::round(true_angle / pi);  // in (-pi/2, pi/2]
    unwrapped = unwrap_axis_angle(modulo, unwrapped);
    EXPECT_NEAR(unwrapped, true_angle, 1e-12) << k;
  }
}

}  // namespace
}  // namespace rbc::membrane
