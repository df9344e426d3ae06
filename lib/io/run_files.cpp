#include "io/run_files.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "io/remake_hint.hpp"

namespace rbc::io {
namespace {

void write_header(H5::H5File& file, const std::string& format, const CaseHeader& h,
                  const Provenance& p) {
  write_attribute(file, "format", format);
  write_attribute(file, "format_version", run_file_version);
  write_attribute(file, "scene", h.scene_text);
  H5::Group parameters = file.createGroup("parameters");
  for (const auto& [name, value] : units::named_values(h.parameters))
    write_attribute(parameters, name, value);
  write_attribute(parameters, "collision", h.scene.numerics.collision);
  write_provenance(file, p);
}

CaseHeader read_header(const H5::H5File& file, const std::string& path) {
  const double version = read_double_attribute(file, "format_version");
  if (version != run_file_version)
    throw std::invalid_argument(fmt::format(
        "format version {} (this build reads {}): rerun the case with this build", version,
        run_file_version));
  CaseHeader h;
  h.scene_text = read_string_attribute(file, "scene");
  h.scene = units::parse_scene(h.scene_text, path + ":/scene");
  h.parameters = units::derive(h.scene);
  return h;
}

/// Snapshot nodes with each cell shifted by whole channel lengths, its centroid in [0, L).
std::vector<double> in_channel(const RawSeries& s) {
  std::vector<double> xy = s.snapshot_nodes;
  const auto n = static_cast<std::size_t>(s.header.parameters.nodes_per_cell);
  const double length = s.header.parameters.nx;
  for (std::size_t first = 0; first < xy.size(); first += 2 * n) {
    double centroid = 0;
    for (std::size_t k = 0; k < n; ++k) centroid += xy[first + 2 * k] / static_cast<double>(n);
    const double shift = -length * std::floor(centroid / length);
    for (std::size_t k = 0; k < n; ++k) xy[first + 2 * k] += shift;
  }
  return xy;
}

/// Each cell's nodes in order and its first again: a closed polyline.
std::vector<int> loops(std::size_t cells, std::size_t per_cell) {
  std::vector<int> out;
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::size_t k = 0; k < per_cell; ++k) out.push_back(static_cast<int>(c * per_cell + k));
    out.push_back(static_cast<int>(c * per_cell));
  }
  return out;
}

}  // namespace

std::vector<double> interleaved(std::span<const membrane::Vec2> points) {
  std::vector<double> xy;
  xy.reserve(2 * points.size());
  for (const membrane::Vec2& r : points) {
    xy.push_back(r.x);
    xy.push_back(r.y);
  }
  return xy;
}

void write_init(const std::string& path, const CaseHeader& header, const Provenance& p,
                const std::vector<membrane::Vec2>& nodes) {
  const units::LatticeParameters& lp = header.parameters;
  if (nodes.size() != static_cast<std::size_t>(lp.cells * lp.nodes_per_cell))
    throw std::logic_error("initial nodes do not match the cell and node counts");
  with_path(path, [&] {
    H5::H5File file(path, H5F_ACC_TRUNC);
    write_header(file, "rbc2d-init", header, p);
    H5::Group cells = file.createGroup("cells");
    write_attribute(cells, "count", static_cast<double>(lp.cells));
    write_attribute(cells, "nodes_per_cell", static_cast<double>(lp.nodes_per_cell));
    write_dataset(cells, "nodes", interleaved(nodes), 2);
    return 0;
  });
}

std::vector<membrane::Vec2> read_initial_nodes(const std::string& path) {
  return with_remake_hint(path, [&] { return with_path(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-init");
    const CaseHeader h = read_header(file, path);
    hsize_t width = 0;
    const std::vector<double> xy = read_dataset(file.openGroup("cells"), "nodes", &width);
    const auto expected = static_cast<std::size_t>(h.parameters.cells * h.parameters.nodes_per_cell);
    if (width != 2 || xy.size() != 2 * expected)
      throw std::invalid_argument("cells/nodes does not hold the scene's cells (corrupt file?)");
    std::vector<membrane::Vec2> nodes(expected);
    for (std::size_t k = 0; k < expected; ++k) nodes[k] = {xy[2 * k], xy[2 * k + 1]};
    return nodes;
  }); });
}

CaseHeader read_init(const std::string& path) {
  return with_remake_hint(path, [&] {
    return with_path(path, [&] { return read_header(open_ours(path, "rbc2d-init"), path); });
  });
}

void RawSeries::append(const SeriesRow& row) {
  const auto ny = static_cast<std::size_t>(header.parameters.ny);
  const std::size_t n = cells();
  if (row.velocity_profile.size() != ny)
    throw std::logic_error("velocity profile has the wrong number of rows");
  const observe::CellSample& c = row.cells;
  if (n > 0) {
    for (const std::vector<double>* v : {&c.x, &c.y, &c.vx, &c.vy, &c.angle, &c.phase})
      if (v->size() != n) throw std::logic_error("cell rows have the wrong number of cells");
    if (c.concentration_profile.size() != ny)
      throw std::logic_error("concentration profile has the wrong number of rows");
  }
  const auto extend = [](std::vector<double>& into, const std::vector<double>& row_values) {
    into.insert(into.end(), row_values.begin(), row_values.end());
  };
  step.push_back(row.step);
  strain.push_back(row.strain);
  mean_velocity.push_back(row.mean_velocity);
  mass.push_back(row.mass);
  max_mach.push_back(row.max_mach);
  extend(velocity_profile, row.velocity_profile);
  if (n == 0) return;
  extend(cell_x, c.x);
  extend(cell_y, c.y);
  extend(cell_vx, c.vx);
  extend(cell_vy, c.vy);
  extend(cell_angle, c.angle);
  extend(cell_phase, c.phase);
  area_drift.push_back(c.area_drift);
  perimeter_drift.push_back(c.perimeter_drift);
  extend(concentration_profile, c.concentration_profile);
  clusters.push_back(static_cast<double>(c.clusters.count));
  aggregated_fraction.push_back(c.clusters.aggregated_fraction);
  mean_cluster_size.push_back(c.clusters.mean_size);
  breakups.push_back(c.breakups);
  crossings.push_back(c.crossings);
}

void RawSeries::append_snapshot(double at, std::span<const membrane::Vec2> nodes) {
  if (nodes.size() != cells() * static_cast<std::size_t>(header.parameters.nodes_per_cell))
    throw std::logic_error("snapshot has the wrong number of nodes");
  snapshot_strain.push_back(at);
  const std::vector<double> xy = interleaved(nodes);
  snapshot_nodes.insert(snapshot_nodes.end(), xy.begin(), xy.end());
}

void RawSeries::append_fields(double at, const observe::FieldSnapshot& f) {
  if (header.parameters.field_interval <= 0)
    throw std::logic_error("field snapshot in a run without field_every");
  const auto size = static_cast<std::size_t>(header.parameters.nx) *
                    static_cast<std::size_t>(header.parameters.ny);
  for (const std::vector<double>* v : {&f.velocity_x, &f.velocity_y, &f.density, &f.inside})
    if (v->size() != size) throw std::logic_error("field snapshot has the wrong size");
  field_strain.push_back(at);
  const auto stored = [](std::vector<double>& into, const std::vector<double>& values) {
    for (const double v : values) into.push_back(static_cast<float>(v));
  };
  stored(field_velocity_x, f.velocity_x);
  stored(field_velocity_y, f.velocity_y);
  stored(field_density, f.density);
  stored(field_inside, f.inside);
}

void write_run_contents(H5::H5File& file, const std::string& format, const RawSeries& s,
                        const Provenance& p) {
  write_header(file, format, s.header, p);
  if (!std::isnan(s.wall_seconds)) {
    write_attribute(file, "wall_seconds", s.wall_seconds);
    write_attribute(file, "cpu_seconds", s.cpu_seconds);
    write_attribute(file, "threads", s.threads);
  }
  const units::LatticeParameters& lp = s.header.parameters;
  const auto ny = static_cast<hsize_t>(lp.ny);
  H5::Group series = file.createGroup("series");
  write_dataset(series, "step", s.step);
  write_dataset(series, "strain", s.strain);
  write_dataset(series, "mean_velocity", s.mean_velocity);
  write_dataset(series, "mass", s.mass);
  write_dataset(series, "max_mach", s.max_mach);
  write_dataset(series, "velocity_profile", s.velocity_profile, ny);
  if (s.cells() > 0) {
    const auto cells = static_cast<hsize_t>(s.cells());
    write_dataset(series, "cell_x", s.cell_x, cells);
    write_dataset(series, "cell_y", s.cell_y, cells);
    write_dataset(series, "cell_vx", s.cell_vx, cells);
    write_dataset(series, "cell_vy", s.cell_vy, cells);
    write_dataset(series, "cell_angle", s.cell_angle, cells);
    write_dataset(series, "cell_phase", s.cell_phase, cells);
    write_dataset(series, "area_drift", s.area_drift);
    write_dataset(series, "perimeter_drift", s.perimeter_drift);
    write_dataset(series, "concentration_profile", s.concentration_profile, ny);
    write_dataset(series, "clusters", s.clusters);
    write_dataset(series, "aggregated_fraction", s.aggregated_fraction);
    write_dataset(series, "mean_cluster_size", s.mean_cluster_size);
    write_dataset(series, "breakups", s.breakups);
    write_dataset(series, "crossings", s.crossings);
    H5::Group snapshots = file.createGroup("snapshots");
    write_dataset(snapshots, "strain", s.snapshot_strain);
    write_dataset(snapshots, "nodes", s.snapshot_nodes,
                  2 * cells * static_cast<hsize_t>(lp.nodes_per_cell));
    // For ParaView (io/xdmf.hpp): the membranes moved into the channel, and closed loops.
    write_dataset(snapshots, "nodes_in_channel", in_channel(s),
                  2 * cells * static_cast<hsize_t>(lp.nodes_per_cell), H5::PredType::NATIVE_FLOAT);
    write_dataset(snapshots, "loops", loops(s.cells(), static_cast<std::size_t>(lp.nodes_per_cell)),
                  static_cast<hsize_t>(lp.nodes_per_cell) + 1);
  }
  if (lp.field_interval > 0) {
    H5::Group fields = file.createGroup("fields");
    write_attribute(fields, "nx", static_cast<double>(lp.nx));
    write_attribute(fields, "ny", static_cast<double>(lp.ny));
    const hsize_t size = static_cast<hsize_t>(lp.nx) * ny;
    write_dataset(fields, "strain", s.field_strain);
    write_dataset(fields, "velocity_x", s.field_velocity_x, size, H5::PredType::NATIVE_FLOAT);
    write_dataset(fields, "velocity_y", s.field_velocity_y, size, H5::PredType::NATIVE_FLOAT);
    write_dataset(fields, "density", s.field_density, size, H5::PredType::NATIVE_FLOAT);
    write_dataset(fields, "inside", s.field_inside, size, H5::PredType::NATIVE_FLOAT);
  }
}

void write_raw(const std::string& path, const RawSeries& s, const Provenance& p) {
  with_path(path, [&] {
    H5::H5File file(path, H5F_ACC_TRUNC);
    write_run_contents(file, "rbc2d-raw", s, p);
    return 0;
  });
}

observe::FieldSnapshot RawSeries::fields(std::size_t k) const {
  if (k >= field_strain.size()) throw std::out_of_range("no such field snapshot");
  const int nx = header.parameters.nx, ny = header.parameters.ny;
  const auto size = static_cast<std::ptrdiff_t>(nx) * ny;
  const auto slice = [&](const std::vector<double>& all) {
    const auto first = all.begin() + static_cast<std::ptrdiff_t>(k) * size;
    return std::vector<double>(first, first + size);
  };
  return {nx, ny, slice(field_velocity_x), slice(field_velocity_y), slice(field_density), slice(field_inside)};
}

RawSeries read_raw(const std::string& path) {
  return with_remake_hint(path, [&] {
    return with_path(path, [&] { return read_run_contents(open_ours(path, "rbc2d-raw"), path); });
  });
}

RawSeries read_run_contents(const H5::H5File& file, const std::string& path) {
  return with_path(path, [&] {
    RawSeries s;
    s.header = read_header(file, path);
    if (file.nameExists("provenance")) {
      const H5::Group provenance = file.openGroup("provenance");
      if (provenance.attrExists("populations"))
        s.populations = read_string_attribute(provenance, "populations");
      if (provenance.attrExists("version")) s.simulated_by = read_string_attribute(provenance, "version");
    }
    if (file.attrExists("wall_seconds")) {
      s.wall_seconds = read_double_attribute(file, "wall_seconds");
      s.cpu_seconds = read_double_attribute(file, "cpu_seconds");
      s.threads = read_double_attribute(file, "threads");
    }
    const H5::Group series = file.openGroup("series");
    s.step = read_dataset(series, "step");
    s.strain = read_dataset(series, "strain");
    s.mean_velocity = read_dataset(series, "mean_velocity");
    s.mass = read_dataset(series, "mass");
    s.max_mach = read_dataset(series, "max_mach");
    hsize_t width = 0;
    s.velocity_profile = read_dataset(series, "velocity_profile", &width);
    const std::size_t n = s.step.size();
    if (s.strain.size() != n || s.mean_velocity.size() != n || s.mass.size() != n ||
        s.max_mach.size() != n || s.velocity_profile.size() != n * width ||
        width != static_cast<hsize_t>(s.header.parameters.ny))
      throw std::invalid_argument("time series have inconsistent lengths (truncated file?)");
    const std::size_t cells = s.cells();
    if (cells > 0) {
      bool ok = true;
      const auto per_cell = [&](const char* name, std::vector<double>& into) {
        hsize_t w = 0;
        into = read_dataset(series, name, &w);
        ok = ok && w == cells && into.size() == n * cells;
      };
      per_cell("cell_x", s.cell_x);
      per_cell("cell_y", s.cell_y);
      per_cell("cell_vx", s.cell_vx);
      per_cell("cell_vy", s.cell_vy);
      per_cell("cell_angle", s.cell_angle);
      per_cell("cell_phase", s.cell_phase);
      s.area_drift = read_dataset(series, "area_drift");
      s.perimeter_drift = read_dataset(series, "perimeter_drift");
      s.concentration_profile = read_dataset(series, "concentration_profile", &width);
      s.clusters = read_dataset(series, "clusters");
      s.aggregated_fraction = read_dataset(series, "aggregated_fraction");
      s.mean_cluster_size = read_dataset(series, "mean_cluster_size");
      s.breakups = read_dataset(series, "breakups");
      s.crossings = read_dataset(series, "crossings");
      const H5::Group snapshots = file.openGroup("snapshots");
      s.snapshot_strain = read_dataset(snapshots, "strain");
      s.snapshot_nodes = read_dataset(snapshots, "nodes", &width);
      const auto nodes = cells * static_cast<std::size_t>(s.header.parameters.nodes_per_cell);
      ok = ok && s.area_drift.size() == n && s.perimeter_drift.size() == n &&
           s.clusters.size() == n && s.aggregated_fraction.size() == n &&
           s.mean_cluster_size.size() == n && s.breakups.size() == n && s.crossings.size() == n &&
           s.concentration_profile.size() == n * static_cast<std::size_t>(s.header.parameters.ny) &&
           s.snapshot_nodes.size() == s.snapshot_strain.size() * 2 * nodes;
      if (!ok) throw std::invalid_argument("cell series have inconsistent lengths (truncated file?)");
    }
    if (file.nameExists("fields")) {
      const H5::Group fields = file.openGroup("fields");
      const auto size = static_cast<hsize_t>(s.header.parameters.nx) *
                        static_cast<hsize_t>(s.header.parameters.ny);
      s.field_strain = read_dataset(fields, "strain");
      bool ok = true;
      for (auto [name, into] : {std::pair{"velocity_x", &s.field_velocity_x}, std::pair{"velocity_y", &s.field_velocity_y},
                                std::pair{"density", &s.field_density}, std::pair{"inside", &s.field_inside}}) {
        hsize_t w = 0;
        *into = read_dataset(fields, name, &w);
        ok = ok && w == size && into->size() == s.field_strain.size() * size;
      }
      if (!ok) throw std::invalid_argument("field snapshots have inconsistent sizes (truncated file?)");
    }
    return s;
  });
}

}  // namespace rbc::io
