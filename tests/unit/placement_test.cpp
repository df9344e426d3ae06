// Dense initial states: exact cell counts and hematocrit, clearances between membranes and from
// the walls, determinism from the seed, and refusal of what cannot be placed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "membrane/cell_geometry.hpp"
#include "suspension/placement.hpp"

namespace rbc::suspension {
namespace {

using membrane::Vec2;

units::Scene seed_channel(double phi) {
  units::Scene s;  // W/R0 = 7.5, L/W = 4, R0 = 8: the seed's channel at the quick resolution
  s.cells.hematocrit = phi;
  return s;
}

void expect_clear(const units::Scene& s, const units::LatticeParameters& p,
                  const std::vector<Vec2>& nodes) {
  const Clearance need = placement_clearance(s, p);
  const auto n = static_cast<std::size_t>(p.nodes_per_cell);
  ASSERT_EQ(nodes.size(), static_cast<std::size_t>(p.cells) * n);
  double closest = 1e300, wall = 1e300;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    wall = std::min({wall, nodes[i].y, p.ny - nodes[i].y});
    for (std::size_t j = (i / n + 1) * n; j < nodes.size(); ++j) {
      Vec2 d = nodes[i] - nodes[j];
      d.x -= p.nx * std::round(d.x / p.nx);
      closest = std::min(closest, norm(d));
    }
  }
  EXPECT_GE(closest, need.cells) << "phi " << p.hematocrit;
  EXPECT_GE(wall, need.wall) << "phi " << p.hematocrit;
  for (std::size_t c = 0; c < static_cast<std::size_t>(p.cells); ++c)  // shapes are intact
    EXPECT_NEAR(membrane::area(std::span(nodes).subspan(c * n, n)), p.cell_area, 1e-9);
}

TEST(Placement, ReachesEveryHematocritOfTheSeedWithClearances) {
  for (const double phi : {0.05, 0.1, 0.2, 0.3, 0.4, 0.46, 0.5}) {
    const units::Scene s = seed_channel(phi);
    const units::LatticeParameters p = units::derive(s);
    const std::vector<Vec2> nodes = initial_cells(s, p);
    expect_clear(s, p, nodes);
    // The achieved phi is exact for the cells placed: n pi R0^2 / (L W), n = round(phi L W / pi R0^2).
    EXPECT_NEAR(p.hematocrit, phi, 0.5 * std::numbers::pi * 64.0 / 14400.0);
    EXPECT_DOUBLE_EQ(p.hematocrit, static_cast<double>(p.cells) * p.cell_area / (p.nx * p.ny));
  }
}

TEST(Placement, DeterministicFromTheSeedAloneAndOrientationsAreRandom) {
  units::Scene s = seed_channel(0.2);
  const units::LatticeParameters p = units::derive(s);
  const auto a = initial_cells(s, p), b = initial_cells(s, p);
  EXPECT_EQ(a, b);
  // Nor on the flow, the contrast or the adhesion: seed k of a Ca sweep starts every Ca from
  // the same arrangement, which claim 7's comparison paired by seed relies on.
  units::Scene other = s;
  other.flow.capillary = 0.9;
  other.flow.reynolds = 2.0;
  other.cells.viscosity_contrast = 10.0;
  other.adhesion.energy = 36.81;
  EXPECT_EQ(initial_cells(other, units::derive(other)), a);
  s.cells.seed = 2;
  EXPECT_NE(initial_cells(s, p), a);
  const auto n = static_cast<std::size_t>(p.nodes_per_cell);
  double spread = 0.0;  // orientations are not all alike
  const double first = membrane::orientation(std::span(a).subspan(0, n)).angle;
  for (std::size_t c = 1; c < static_cast<std::size_t>(p.cells); ++c)
    spread = std::max(spread, std::abs(membrane::orientation(std::span(a).subspan(c * n, n)).angle - first));
  EXPECT_GT(spread, 0.5);
}

TEST(Placement, RefusesAHematocritThatCannotBePlaced) {
  const units::Scene s = seed_channel(0.6);
  const units::LatticeParameters p = units::derive(s);
  try {
    initial_cells(s, p);
    FAIL() << "phi = 0.6 was placed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rbc::suspension
