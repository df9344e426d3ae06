// Aggregates: which cells are bound, across the periodic edge too, and break-up counting.
#include <gtest/gtest.h>

#include "membrane/cell_shape.hpp"
#include "observe/clusters.hpp"

namespace rbc::observe {
namespace {

using membrane::Vec2;

// Circles-ish cells of R0 = 4 (30 nodes) at the given centres, long axes along x.
std::vector<Vec2> cells_at(std::initializer_list<Vec2> centres) {
  std::vector<Vec2> nodes;
  for (const Vec2 c : centres) {
    const auto cell = membrane::reduced_area_cell(0.65, 4.0, 30, c, 0.0);
    nodes.insert(nodes.end(), cell.begin(), cell.end());
  }
  return nodes;
}

TEST(Clusters, CellsWithinTheThresholdAreOneAggregate) {
  // A cell is ~14 long and ~4.6 thick. Cells 0 and 1 stacked with a 1-unit gap; cell 2 far;
  // cell 3 just across the periodic edge from cell 2 (gap 1).
  const auto nodes = cells_at({{20.0, 10.0}, {20.0, 15.6}, {52.0, 25.0}, {52.0 + 15.0 - 60.0, 25.0}});
  const Clusters c = find_clusters(nodes, 30, 60.0, 40.0, 3.0);
  EXPECT_EQ(c.count, 2u);
  EXPECT_EQ(c.label[1], c.label[0]);
  EXPECT_EQ(c.label[3], c.label[2]);
  EXPECT_NE(c.label[0], c.label[2]);
  EXPECT_DOUBLE_EQ(c.aggregated_fraction, 1.0);
  EXPECT_DOUBLE_EQ(c.mean_size, 2.0);
  const Clusters apart = find_clusters(nodes, 30, 60.0, 40.0, 0.5);  // threshold below the gaps
  EXPECT_EQ(apart.count, 4u);
  EXPECT_DOUBLE_EQ(apart.aggregated_fraction, 0.0);
  EXPECT_EQ(breakups(c, apart), 2u);  // each doublet split once
  EXPECT_EQ(breakups(apart, c), 0u);  // forming aggregates is not a break-up
}

}  // namespace
}  // namespace rbc::observe
