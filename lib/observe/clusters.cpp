#include "observe/clusters.hpp"

#include <map>
#include <numeric>
#include <set>

#include "contact/cell_list.hpp"

namespace rbc::observe {

Clusters find_clusters(std::span<const membrane::Vec2> nodes, std::size_t per_cell,
                       double length, double width, double threshold) {
  const std::size_t cells = per_cell ? nodes.size() / per_cell : 0;
  std::vector<std::size_t> parent(cells);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  if (cells > 1) {
    contact::CellList list(length, width, threshold);
    list.build(nodes, per_cell);
    list.for_each_pair([&](std::size_t i, std::size_t j, membrane::Vec2) {
      const std::size_t a = root(i / per_cell), b = root(j / per_cell);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    });
  }
  Clusters c;
  c.label.resize(cells);
  std::map<std::size_t, std::size_t> size;
  for (std::size_t k = 0; k < cells; ++k) ++size[c.label[k] = root(k)];
  c.count = size.size();
  std::size_t aggregated = 0;
  for (const auto& [label, n] : size) aggregated += n > 1 ? n : 0;
  c.aggregated_fraction = cells ? static_cast<double>(aggregated) / static_cast<double>(cells) : 0.0;
  c.mean_size = c.count ? static_cast<double>(cells) / static_cast<double>(c.count) : 0.0;
  return c;
}

std::size_t breakups(const Clusters& before, const Clusters& after) {
  std::map<std::size_t, std::set<std::size_t>> spread;
  for (std::size_t k = 0; k < before.label.size() && k < after.label.size(); ++k)
    spread[before.label[k]].insert(after.label[k]);
  std::size_t events = 0;
  for (const auto& [label, parts] : spread) events += parts.size() - 1;
  return events;
}

}  // namespace rbc::observe
