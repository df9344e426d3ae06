#include "io/run_files.hpp"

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

void write_init(const std::string& path, const CaseHeader& header, const Provenance& p) {
  guarded(path, [&] {
    H5::H5File file(path, H5F_ACC_TRUNC);
    write_header(file, "rbc2d-init", header, p);
    H5::Group cells = file.createGroup("cells");
    write_attribute(cells, "count", static_cast<double>(header.parameters.cells));
    return 0;
  });
}

CaseHeader read_init(const std::string& path) {
  return guarded(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-init");
    return read_header(file, path);
  });
}

RawWriter::RawWriter(const std::string& path, const CaseHeader& header, const Provenance& p)
    : profile_width_(static_cast<std::size_t>(header.parameters.ny)) {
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
    return 0;
  });
}

void RawWriter::append(const SeriesRow& row) {
  if (row.velocity_profile.size() != profile_width_)
    throw std::logic_error("velocity profile has the wrong number of rows");
  step_->append(row.step);
  strain_->append(row.strain);
  mean_velocity_->append(row.mean_velocity);
  mass_->append(row.mass);
  max_mach_->append(row.max_mach);
  profile_->append(row.velocity_profile.data());
  file_.flush(H5F_SCOPE_GLOBAL);
}

void RawWriter::close() { file_.close(); }

RawSeries read_raw(const std::string& path) {
  return guarded(path, [&] {
    const H5::H5File file = open_ours(path, "rbc2d-raw");
    RawSeries s;
    s.header = read_header(file, path);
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
    return s;
  });
}

}  // namespace rbc::io
