// Two cells: adhesion pulls a doublet together at rest until the membranes sit near the flat
// optimum d*, and with adhesion off the contact core keeps two cells pushed together from
// crossing.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include "membrane/cell_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "contact/adhesion.hpp"
#include "membrane/cell_shape.hpp"
#include "membranes_cross.hpp"
#include "suspension/channel.hpp"

namespace rbc::validation {
namespace {

using membrane::Vec2;

struct Doublet {
  units::Scene scene;
  units::LatticeParameters p;
  std::vector<Vec2> nodes;
};

// Two cells of R0 = 8, long axes along x, one above the other with a membrane gap `gap`
// (units of sigma), in a 64 x 96 box between walls (W/R0 = 8).
Doublet doublet(double eps_bar, double gap, double capillary = 1.0, double lambda = 1.0,
                double radius = 8.0) {
  Doublet d;
  d.scene.channel.width_um = 24.0;
  d.scene.channel.length = 1.5;
  d.scene.cells.radius_um = 3.0;
  d.scene.cells.count = 2;
  d.scene.flow.kind = "shear";
  d.scene.flow.capillary = capillary;
  d.scene.cells.viscosity_contrast = lambda;
  d.scene.flow.reynolds = 3.2;
  d.scene.adhesion.energy = eps_bar;
  d.scene.numerics.radius_lattice = radius;
  d.p = units::derive(d.scene);
  const auto probe = membrane::reduced_area_cell(0.65, d.p.radius, d.p.nodes_per_cell, {}, 0.0);
  double half_height = 0.0;
  for (const Vec2& r : probe) half_height = std::max(half_height, r.y);
  const double offset = half_height + 0.5 * gap * d.p.sigma;
  for (const double sign : {-1.0, 1.0}) {
    const auto cell = membrane::reduced_area_cell(0.65, d.p.radius, d.p.nodes_per_cell,
                                                  {0.5 * d.p.nx, 0.5 * d.p.ny + sign * offset}, 0.0);
    d.nodes.insert(d.nodes.end(), cell.begin(), cell.end());
  }
  return d;
}

struct Contact {
  double closest;  ///< smallest node distance between the cells
  double length;   ///< l0 x nodes of cell 0 within 1.5 sigma of cell 1
  double mean_gap; ///< mean distance of those nodes to cell 1
};

Contact measure(const suspension::Suspension& s, const units::LatticeParameters& p) {
  const auto a = s.cells().cell(0), b = s.cells().cell(1);
  Contact c{1e300, 0.0, 0.0};
  int n = 0;
  for (const Vec2& r : a) {
    double nearest = 1e300;
    for (const Vec2& q : b) nearest = std::min(nearest, norm(r - q));
    c.closest = std::min(c.closest, nearest);
    if (nearest < 1.5 * p.sigma) {
      ++n;
      c.mean_gap += nearest;
    }
  }
  c.length = n * p.node_spacing;
  c.mean_gap = n ? c.mean_gap / n : 0.0;
  return c;
}

suspension::Suspension make(const Doublet& d, bool at_rest) {
  fluid::FluidConfig f = suspension::channel_config(d.scene, d.p);
  if (at_rest) f.wall_speed_bottom = f.wall_speed_top = 0.0;
  suspension::Suspension s(f, suspension::Cells(d.p.nodes_per_cell, d.nodes),
                           suspension::coupling_config(d.scene, d.p));
  if (!at_rest) suspension::start_flow(s.fluid(), d.scene, d.p);
  return s;
}

void advance(suspension::Suspension& s, const units::LatticeParameters& p, double strain) {
  const auto steps = static_cast<long>(std::round(strain * p.steps_per_strain));
  for (long i = 0; i < steps; ++i) s.step();
}

// eps_bar = 50, started 1.4 sigma apart at rest: the membranes zip together within one
// relaxation time (eta0 R0^3 / kappa) and stay at a gap near d* = 0.947 sigma.
TEST(Doublet, AdheresAtRestWithTheMembranesNearTheFlatOptimum) {
  const Doublet d = doublet(50.0, 1.4);
  suspension::Suspension s = make(d, true);
  const Contact start = measure(s, d.p);
  advance(s, d.p, 2.0);
  const Contact mid = measure(s, d.p);
  advance(s, d.p, 2.0);
  const Contact end = measure(s, d.p);
  EXPECT_GT(end.length, 1.5 * start.length) << "contact did not grow";
  EXPECT_NEAR(end.length, mid.length, 0.02 * end.length) << "contact still changing";
  EXPECT_NEAR(end.mean_gap, d.p.adhesion_distance, 0.1 * d.p.adhesion_distance);
  EXPECT_GT(end.closest, 0.85 * d.p.sigma);
  RecordProperty("contact_start_over_R0", fmt::format("{:.3f}", start.length / d.p.radius));
  RecordProperty("contact_end_over_R0", fmt::format("{:.3f}", end.length / d.p.radius));
  RecordProperty("gap_over_dstar", fmt::format("{:.3f}", end.mean_gap / d.p.adhesion_distance));
}


// eps_bar = 0: two cells started pressed together (membranes 0.6 sigma apart) at rest are
// pushed apart by the contact core until the gap nears sigma, where it stops acting (its force
// falls like (sigma - r)^2, so the last few per cent take long: 0.95 sigma after 3 units).
TEST(Doublet, WithoutAdhesionTheContactCorePartsPressedCellsToItsRangeOnly) {
  const Doublet d = doublet(0.0, 0.6);
  suspension::Suspension s = make(d, true);
  advance(s, d.p, 3.0);
  const Contact end = measure(s, d.p);
  EXPECT_FALSE(membranes_cross(s.cells().cell(0), s.cells().cell(1)));
  EXPECT_GT(end.closest, 0.9 * d.p.sigma);
  EXPECT_LT(end.closest, 1.1 * d.p.sigma) << "pushed further than the core's range";
  RecordProperty("closest_over_sigma_at_rest", fmt::format("{:.3f}", end.closest / d.p.sigma));
}

// eps_bar = 0 in shear: the same pressed pair, stacked across the flow, is sheared past itself
// (the upper cell moves right, the lower left) and must slide without the membranes crossing.
TEST(Doublet, WithoutAdhesionPressedCellsSlidePastEachOtherInShearWithoutCrossing) {
  const Doublet d = doublet(0.0, 0.6);
  suspension::Suspension s = make(d, false);
  double closest = 1e300;
  for (int sample = 0; sample < 40; ++sample) {
    advance(s, d.p, 0.1);
    closest = std::min(closest, measure(s, d.p).closest);
    ASSERT_FALSE(membranes_cross(s.cells().cell(0), s.cells().cell(1))) << "crossed at sample " << sample;
  }
  EXPECT_GT(closest, 0.5 * d.p.sigma) << "membranes came too close";
  const double slid = membrane::centroid(s.cells().cell(1)).x - membrane::centroid(s.cells().cell(0)).x;
  EXPECT_GT(slid, 0.5 * d.p.radius) << "the cells did not slide";
  RecordProperty("closest_over_sigma_in_shear", fmt::format("{:.3f}", closest / d.p.sigma));
}

// A doublet adhered at the flat optimum (gap d*), stacked across a shear flow, run for `strain`
// units: the strain at which the membranes first part beyond the adhesion range r_c (no force
// left between them), or NaN if they stay bound.
struct Peel {
  double separated_at = std::nan("");
  double largest_gap = 0;  ///< largest closest-node distance seen, units of sigma
};

Peel shear_doublet(double eps_bar, double capillary, double lambda, double strain,
                   double radius = 8.0) {
  const Doublet d = doublet(eps_bar, 0.947, capillary, lambda, radius);
  suspension::Suspension s = make(d, false);
  Peel peel;
  const double every = 0.1;
  for (int sample = 1; sample * every <= strain + 1e-9; ++sample) {
    advance(s, d.p, every);
    const Contact c = measure(s, d.p);
    peel.largest_gap = std::max(peel.largest_gap, c.closest / d.p.sigma);
    if (c.closest > d.p.cutoff) {
      peel.separated_at = sample * every;
      break;
    }
  }
  return peel;
}

// The seed's sec. 3.1 and Abbasi et al. 2021 (doublets in shear): at physiological adhesion
// (eps_bar = 36.81) a lambda = 1 doublet is peeled apart by tank-treading once the flow is
// strong enough, while a lambda = 10 doublet (its cells tumble alone) stays bound at that flow.
// Scan Ca over the seed's values and beyond, 30 strain units each; measured at R0 = 8 (and
// R0 = 12, docs/validation.md): bound at Ca = 25 and 90 (90: also for 40 strain units), parted
// at Ca = 150 after ~22 strain units (27 at R0 = 12).
TEST(Doublet, InShearPhysiologicalAdhesionPeelsAtLambda1AndHoldsAtLambda10) {
  const double eps_bar = 36.81, strain = 30.0;
  double critical = std::nan("");
  for (const double ca : {25.0, 90.0, 150.0, 250.0}) {
    const Peel p = shear_doublet(eps_bar, ca, 1.0, strain);
    RecordProperty(fmt::format("lambda1_Ca{}_largest_gap_over_sigma", ca),
                   fmt::format("{:.3f}", p.largest_gap));
    if (ca == 25.0) {
      EXPECT_TRUE(std::isnan(p.separated_at)) << "parted already at Ca = 25";
    }
    if (!std::isnan(p.separated_at)) {
      critical = ca;
      RecordProperty("lambda1_parted_at_strain", fmt::format("{:.1f}", p.separated_at));
      break;
    }
  }
  ASSERT_FALSE(std::isnan(critical)) << "the lambda = 1 doublet never parted up to Ca = 250";
  RecordProperty("lambda1_parting_Ca", fmt::format("{}", critical));
  const Peel held = shear_doublet(eps_bar, critical, 10.0, strain);
  EXPECT_TRUE(std::isnan(held.separated_at))
      << "the lambda = 10 doublet parted at Ca = " << critical << ", strain " << held.separated_at;
  RecordProperty("lambda10_largest_gap_over_sigma", fmt::format("{:.3f}", held.largest_gap));
}

}  // namespace
}  // namespace rbc::validation
