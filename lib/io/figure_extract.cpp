#include "io/figure_extract.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rbc::io {

namespace {

std::size_t nearest(const std::vector<double>& strain, double t) {
  std::size_t best = 0;
  for (std::size_t s = 1; s < strain.size(); ++s)
    if (std::abs(strain[s] - t) < std::abs(strain[best] - t)) best = s;
  return best;
}

}  // namespace

std::vector<std::size_t> drawn_snapshots(const std::vector<double>& strain, std::size_t n) {
  std::vector<std::size_t> picks;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t best = nearest(strain, strain.back() * static_cast<double>(k + 1) / static_cast<double>(n));
    picks.push_back(k > 0 ? std::max(best, picks.back() + 1) : best);
  }
  for (std::size_t k = n; k-- > 0;)  // pushed past the end: pull back, keeping them distinct
    picks[k] = std::min(picks[k], strain.size() - n + k);
  return picks;
}

namespace {

// The membrane snapshots a figure can draw (see figure_extract in the header).
void keep_drawn_snapshots(const RawSeries& raw, RawSeries& out) {
  const std::vector<double>& strain = raw.snapshot_strain;
  out.snapshot_strain = strain;
  out.snapshot_nodes = raw.snapshot_nodes;
  if (strain.size() <= 2 * most_drawn_times) return;
  std::set<std::size_t> keep;
  for (std::size_t n = 1; n <= most_drawn_times; ++n)
    for (const std::size_t s : drawn_snapshots(strain, n)) keep.insert(s);
  const std::size_t block = raw.snapshot_nodes.size() / strain.size();
  out.snapshot_strain.clear();
  out.snapshot_nodes.clear();
  for (const std::size_t s : keep) {
    out.snapshot_strain.push_back(strain[s]);
    const auto from = raw.snapshot_nodes.begin() + static_cast<std::ptrdiff_t>(s * block);
    out.snapshot_nodes.insert(out.snapshot_nodes.end(), from, from + static_cast<std::ptrdiff_t>(block));
  }
}

// The header and what the figures read of how the run went: its cost and the code it ran.
RawSeries bare(const RawSeries& raw) {
  RawSeries out;
  out.header = raw.header;
  out.wall_seconds = raw.wall_seconds;
  out.cpu_seconds = raw.cpu_seconds;
  out.threads = raw.threads;
  out.populations = raw.populations;
  out.simulated_by = raw.simulated_by;
  return out;
}

}  // namespace

RawSeries figure_extract(const RawSeries& raw) {
  if (raw.header.scene.flow.kind != "shear") {
    RawSeries out = bare(raw);
    keep_drawn_snapshots(raw, out);
    return out;
  }
  RawSeries out = raw;
  out.field_strain.clear();
  out.field_velocity_x.clear();
  out.field_velocity_y.clear();
  out.field_density.clear();
  out.field_inside.clear();
  return out;
}

RawSeries field_extract(const RawSeries& raw) {
  if (raw.field_strain.empty()) throw std::invalid_argument("the run wrote no field snapshot (its run.field_every is 0)");
  RawSeries out = bare(raw);
  const std::size_t last = raw.field_strain.size() - 1;
  const std::size_t size = raw.field_velocity_x.size() / raw.field_strain.size();
  const auto tail = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(last * size), v.end());
  };
  out.field_strain = {raw.field_strain.back()};
  out.field_velocity_x = tail(raw.field_velocity_x);
  out.field_velocity_y = tail(raw.field_velocity_y);
  out.field_density = tail(raw.field_density);
  out.field_inside = tail(raw.field_inside);
  if (!raw.snapshot_strain.empty()) {
    const std::size_t s = nearest(raw.snapshot_strain, raw.field_strain.back());
    const std::size_t block = raw.snapshot_nodes.size() / raw.snapshot_strain.size();
    out.snapshot_strain = {raw.snapshot_strain[s]};
    const auto from = raw.snapshot_nodes.begin() + static_cast<std::ptrdiff_t>(s * block);
    out.snapshot_nodes.assign(from, from + static_cast<std::ptrdiff_t>(block));
  }
  return out;
}

}  // namespace rbc::io
