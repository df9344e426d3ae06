#pragma once
// Aggregates: cells whose membranes come within `threshold` of each other belong to one cluster
// (union-find over the node pairs the cell list finds). The threshold is 1.5 sigma: adhered
// membranes sit at ~0.95 sigma (d*), the contact core keeps touching ones at ~sigma, and cells
// farther apart than the adhesion well's main part are not bound.
#include <span>
#include <vector>

#include "membrane/vec2.hpp"

namespace rbc::observe {

/// Relative to sigma.
inline constexpr double cluster_threshold = 1.5;

struct Clusters {
  std::vector<std::size_t> label;  ///< per cell: the smallest cell index of its cluster
  std::size_t count = 0;           ///< clusters, single cells included
  double aggregated_fraction = 0;  ///< fraction of cells in clusters of two or more
  double mean_size = 0;            ///< cells per cluster
};

/// `length`, `width`: the channel (periodic in x).
Clusters find_clusters(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                       double length, double width, double threshold);

/// Break-up events between two samples: for every cluster of the earlier sample, the number of
/// clusters its cells are spread over in the later one, less one.
std::size_t breakups(const Clusters& before, const Clusters& after);

}  // namespace rbc::observe
