#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

#include "io/hdf5_file.hpp"

namespace rbc::io {
namespace {

std::vector<membrane::Vec2> points(const H5::Group& group, const std::string& name) {
  hsize_t width = 0;
  const std::vector<double> xy = read_dataset(group, name, &width);
  if (!xy.empty() && width != 2) throw std::invalid_argument("state/" + name + " is not of (x, y) rows");
  std::vector<membrane::Vec2> out(xy.size() / 2);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {xy[2 * k], xy[2 * k + 1]};
  return out;
}

void write_cell_sample(H5::Group& g, const observe::CellSample& c) {
  write_dataset(g, "x", c.x);
  write_dataset(g, "y", c.y);
  write_dataset(g, "vx", c.vx);
  write_dataset(g, "vy", c.vy);
  write_dataset(g, "angle", c.angle);
  write_dataset(g, "phase", c.phase);
  write_dataset(g, "concentration_profile", c.concentration_profile);
  write_dataset(g, "cluster_label",
                std::vector<double>(c.clusters.label.begin(), c.clusters.label.end()));
  write_attribute(g, "area_drift", c.area_drift);
  write_attribute(g, "perimeter_drift", c.perimeter_drift);
  write_attribute(g, "cluster_count", static_cast<double>(c.clusters.count));
  write_attribute(g, "aggregated_fraction", c.clusters.aggregated_fraction);
  write_attribute(g, "mean_cluster_size", c.clusters.mean_size);
  write_attribute(g, "breakups", c.breakups);
  write_attribute(g, "crossings", c.crossings);
}

observe::CellSample read_cell_sample(const H5::Group& g) {
  observe::CellSample c;
  c.x = read_dataset(g, "x");
  c.y = read_dataset(g, "y");
  c.vx = read_dataset(g, "vx");
  c.vy = read_dataset(g, "vy");
  c.angle = read_dataset(g, "angle");
  c.phase = read_dataset(g, "phase");
  c.concentration_profile = read_dataset(g, "concentration_profile");
  for (const double label : read_dataset(g, "cluster_label"))
    c.clusters.label.push_back(static_cast<std::size_t>(label));
  c.area_drift = read_double_attribute(g, "area_drift");
  c.perimeter_drift = read_double_attribute(g, "perimeter_drift");
  c.clusters.count = static_cast<std::size_t>(read_double_attribute(g, "cluster_count"));
  c.clusters.aggregated_fraction = read_double_attribute(g, "aggregated_fraction");
  c.clusters.mean_size = read_double_attribute(g, "mean_cluster_size");
  c.breakups = read_double_attribute(g, "breakups");
  c.crossings = read_double_attribute(g, "crossings");
  return c;
}

}  // namespace

void write_checkpoint(const std::string& path, const RawSeries& series, const Checkpoint& c,
                      const Provenance& p) {
  with_path(path, [&] {
    H5::H5File file(path, H5F_ACC_TRUNC);
    write_run_contents(file, "rbc2d-checkpoint", series, p);
    H5::Group state = file.createGroup("state");
    write_attribute(state, "step", static_cast<double>(c.step));
    write_attribute(state, "output_interval", static_cast<double>(c.output_interval));
    write_attribute(state, "initial_nodes", c.initial_nodes);
    write_attribute(state, "wall_seconds", c.wall_seconds);
    write_attribute(state, "cpu_seconds", c.cpu_seconds);
    const fluid::FluidState& f = c.suspension.fluid;
    write_dataset(state, "populations", f.populations);
    write_dataset(state, "force_x", f.force_x);
    write_dataset(state, "force_y", f.force_y);
    write_dataset(state, "velocity_x", f.velocity_x);
    write_dataset(state, "velocity_y", f.velocity_y);
    write_dataset(state, "nodes", interleaved(c.suspension.nodes), 2);
    write_dataset(state, "node_velocities", interleaved(c.suspension.node_velocities), 2);
    write_dataset(state, "pair_reference", interleaved(c.suspension.pair_reference), 2);
    write_attribute(state, "pair_builds", static_cast<double>(c.suspension.pair_builds));
    write_attribute(state, "profile_samples", static_cast<double>(c.profile_sums.samples));
    write_dataset(state, "profile_velocity", c.profile_sums.velocity);
    write_dataset(state, "profile_concentration", c.profile_sums.concentration);
    write_dataset(state, "fluxes", c.fluxes);
    write_dataset(state, "cell_velocities", c.cell_velocities);
    H5::Group previous = state.createGroup("previous_cells");
    write_cell_sample(previous, c.previous);
    return 0;
  });
}

CheckpointFile read_checkpoint(const std::string& path) {
  return with_path(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-checkpoint");
    CheckpointFile out{read_run_contents(file, path), {}};
    if (!file.nameExists("state")) throw std::invalid_argument("no group state (corrupt file?)");
    const H5::Group state = file.openGroup("state");
    Checkpoint& c = out.checkpoint;
    c.step = static_cast<std::int64_t>(read_double_attribute(state, "step"));
    c.output_interval = static_cast<std::int64_t>(read_double_attribute(state, "output_interval"));
    c.initial_nodes = read_string_attribute(state, "initial_nodes");
    c.wall_seconds = read_double_attribute(state, "wall_seconds");
    c.cpu_seconds = read_double_attribute(state, "cpu_seconds");
    fluid::FluidState& f = c.suspension.fluid;
    f.populations = read_dataset(state, "populations");
    f.force_x = read_dataset(state, "force_x");
    f.force_y = read_dataset(state, "force_y");
    f.velocity_x = read_dataset(state, "velocity_x");
    f.velocity_y = read_dataset(state, "velocity_y");
    c.suspension.nodes = points(state, "nodes");
    c.suspension.node_velocities = points(state, "node_velocities");
    c.suspension.pair_reference = points(state, "pair_reference");
    c.suspension.pair_builds = static_cast<std::size_t>(read_double_attribute(state, "pair_builds"));
    c.profile_sums.samples = static_cast<std::size_t>(read_double_attribute(state, "profile_samples"));
    c.profile_sums.velocity = read_dataset(state, "profile_velocity");
    c.profile_sums.concentration = read_dataset(state, "profile_concentration");
    c.fluxes = read_dataset(state, "fluxes");
    c.cell_velocities = read_dataset(state, "cell_velocities");
    c.previous = read_cell_sample(state.openGroup("previous_cells"));
    if (c.step < 0 || c.output_interval < 1 ||
        out.series.rows() != static_cast<std::size_t>(c.step / c.output_interval + 1))
      throw std::invalid_argument("state does not match the series it holds (corrupt file?)");
    return out;
  });
}

std::string digest(std::span<const membrane::Vec2> nodes) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime
  for (const membrane::Vec2& r : nodes)
    for (const double v : {r.x, r.y}) {
      unsigned char bytes[sizeof v];
      std::memcpy(bytes, &v, sizeof v);
      for (const unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
    }
  return fmt::format("{:016x}", h);
}

}  // namespace rbc::io
