#include "io/run_files.hpp"

#include <fmt/format.h>

#include <stdexcept>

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

template <class Fn>
auto guarded(const std::string& path, Fn&& fn) {
  try {
    return fn();
  } catch (const H5::Exception& e) {
    throw std::invalid_argument(path + ": HDF5 error in " + e.getFuncName() + ": " +
                                e.getDetailMsg());
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    throw std::invalid_argument(what.starts_with(path) ? what : path + ": " + what);
  }
}

}  // namespace

void write_init(const std::string& path, const CaseHeader& header, const Provenance& p,
                const std::vector<membrane::Vec2>& nodes) {
  const units::LatticeParameters& lp = header.parameters;
  if (nodes.size() != static_cast<std::size_t>(lp.cells * lp.nodes_per_cell))
    throw std::logic_error("initial nodes do not match the cell and node counts");
  guarded(path, [&] {
    H5::H5File file(path, H5F_ACC_TRUNC);
    write_header(file, "rbc2d-init", header, p);
    H5::Group cells = file.createGroup("cells");
    write_attribute(cells, "count", static_cast<double>(lp.cells));
    write_attribute(cells, "nodes_per_cell", static_cast<double>(lp.nodes_per_cell));
    GrowingDataset data(cells, "nodes", 2);
    for (const membrane::Vec2& r : nodes) {
      const double row[2] = {r.x, r.y};
      data.append(row);
    }
    return 0;
  });
}

std::vector<membrane::Vec2> read_initial_nodes(const std::string& path) {
  return guarded(path, [&] {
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
  });
}

CaseHeader read_init(const std::string& path) {
  return guarded(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-init");
    return read_header(file, path);
  });
}

RawWriter::RawWriter(const std::string& path, const CaseHeader& header, const Provenance& p)
    : profile_width_(static_cast<std::size_t>(header.parameters.ny)),
      cells_(static_cast<std::size_t>(header.parameters.cells)),
      nodes_(cells_ * static_cast<std::size_t>(header.parameters.nodes_per_cell)),
      field_size_(static_cast<std::size_t>(header.parameters.nx) *
                  static_cast<std::size_t>(header.parameters.ny)) {
  guarded(path, [&] {
    file_ = H5::H5File(path, H5F_ACC_TRUNC);
    write_header(file_, "rbc2d-raw", header, p);
    series_ = file_.createGroup("series");
    step_ = std::make_unique<GrowingDataset>(series_, "step", 1);
    strain_ = std::make_unique<GrowingDataset>(series_, "strain", 1);
    mean_velocity_ = std::make_unique<GrowingDataset>(series_, "mean_velocity", 1);
    mass_ = std::make_unique<GrowingDataset>(series_, "mass", 1);
    max_mach_ = std::make_unique<GrowingDataset>(series_, "max_mach", 1);
    profile_ = std::make_unique<GrowingDataset>(series_, "velocity_profile", profile_width_);
    if (cells_ > 0) {
      const auto per_cell = [&](const char* name) {
        return std::make_unique<GrowingDataset>(series_, name, cells_);
      };
      cell_x_ = per_cell("cell_x");
      cell_y_ = per_cell("cell_y");
      cell_vx_ = per_cell("cell_vx");
      cell_vy_ = per_cell("cell_vy");
      cell_angle_ = per_cell("cell_angle");
      cell_phase_ = per_cell("cell_phase");
      area_drift_ = std::make_unique<GrowingDataset>(series_, "area_drift", 1);
      perimeter_drift_ = std::make_unique<GrowingDataset>(series_, "perimeter_drift", 1);
      concentration_ =
          std::make_unique<GrowingDataset>(series_, "concentration_profile", profile_width_);
      clusters_ = std::make_unique<GrowingDataset>(series_, "clusters", 1);
      aggregated_ = std::make_unique<GrowingDataset>(series_, "aggregated_fraction", 1);
      cluster_size_ = std::make_unique<GrowingDataset>(series_, "mean_cluster_size", 1);
      breakups_ = std::make_unique<GrowingDataset>(series_, "breakups", 1);
      crossings_ = std::make_unique<GrowingDataset>(series_, "crossings", 1);
      H5::Group snapshots = file_.createGroup("snapshots");
      snapshot_strain_ = std::make_unique<GrowingDataset>(snapshots, "strain", 1);
      snapshot_nodes_ = std::make_unique<GrowingDataset>(snapshots, "nodes", 2 * nodes_);
    }
    if (header.parameters.field_interval > 0) {
      H5::Group fields = file_.createGroup("fields");
      write_attribute(fields, "nx", static_cast<double>(header.parameters.nx));
      write_attribute(fields, "ny", static_cast<double>(header.parameters.ny));
      const auto field = [&](const char* name) {
        return std::make_unique<GrowingDataset>(fields, name, field_size_, H5::PredType::NATIVE_FLOAT);
      };
      field_strain_ = std::make_unique<GrowingDataset>(fields, "strain", 1);
      field_ux_ = field("velocity_x");
      field_uy_ = field("velocity_y");
      field_rho_ = field("density");
      field_inside_ = field("inside");
    }
    return 0;
  });
}

void RawWriter::append(const SeriesRow& row) {
  // Every check before the first write, so a refused row leaves the series aligned.
  if (row.velocity_profile.size() != profile_width_)
    throw std::logic_error("velocity profile has the wrong number of rows");
  const observe::CellSample& c = row.cells;
  if (cells_ > 0) {
    for (const std::vector<double>* v : {&c.x, &c.y, &c.vx, &c.vy, &c.angle, &c.phase})
      if (v->size() != cells_) throw std::logic_error("cell rows have the wrong number of cells");
    if (c.concentration_profile.size() != profile_width_)
      throw std::logic_error("concentration profile has the wrong number of rows");
  }
  step_->append(row.step);
  strain_->append(row.strain);
  mean_velocity_->append(row.mean_velocity);
  mass_->append(row.mass);
  max_mach_->append(row.max_mach);
  profile_->append(row.velocity_profile.data());
  if (cells_ > 0) {
    cell_x_->append(c.x.data());
    cell_y_->append(c.y.data());
    cell_vx_->append(c.vx.data());
    cell_vy_->append(c.vy.data());
    cell_angle_->append(c.angle.data());
    cell_phase_->append(c.phase.data());
    area_drift_->append(c.area_drift);
    perimeter_drift_->append(c.perimeter_drift);
    concentration_->append(c.concentration_profile.data());
    clusters_->append(static_cast<double>(c.clusters.count));
    aggregated_->append(c.clusters.aggregated_fraction);
    cluster_size_->append(c.clusters.mean_size);
    breakups_->append(c.breakups);
    crossings_->append(c.crossings);
  }
  file_.flush(H5F_SCOPE_GLOBAL);
}

void RawWriter::append_snapshot(double strain, std::span<const membrane::Vec2> nodes) {
  if (nodes.size() != nodes_) throw std::logic_error("snapshot has the wrong number of nodes");
  std::vector<double> xy(2 * nodes_);
  for (std::size_t k = 0; k < nodes_; ++k) {
    xy[2 * k] = nodes[k].x;
    xy[2 * k + 1] = nodes[k].y;
  }
  snapshot_strain_->append(strain);
  snapshot_nodes_->append(xy.data());
  file_.flush(H5F_SCOPE_GLOBAL);
}

void RawWriter::append_fields(double strain, const observe::FieldSnapshot& f) {
  if (!field_strain_) throw std::logic_error("field snapshot in a run without field_every");
  for (const std::vector<double>* v : {&f.velocity_x, &f.velocity_y, &f.density, &f.inside})
    if (v->size() != field_size_) throw std::logic_error("field snapshot has the wrong size");
  field_strain_->append(strain);
  field_ux_->append(f.velocity_x.data());
  field_uy_->append(f.velocity_y.data());
  field_rho_->append(f.density.data());
  field_inside_->append(f.inside.data());
  file_.flush(H5F_SCOPE_GLOBAL);
}

void RawWriter::write_cost(double wall_seconds, double cpu_seconds, int threads) {
  write_attribute(file_, "wall_seconds", wall_seconds);
  write_attribute(file_, "cpu_seconds", cpu_seconds);
  write_attribute(file_, "threads", static_cast<double>(threads));
  file_.flush(H5F_SCOPE_GLOBAL);
}

void RawWriter::close() { file_.close(); }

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
  return guarded(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-raw");
    RawSeries s;
    s.header = read_header(file, path);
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
