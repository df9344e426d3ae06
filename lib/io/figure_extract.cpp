#include "io/figure_extract.hpp"

namespace rbc::io {

RawSeries figure_extract(const RawSeries& raw) {
  RawSeries out;
  out.header = raw.header;
  if (raw.header.scene.flow.kind == "shear") {
    out = raw;
    out.field_strain.clear();
    out.field_velocity_x.clear();
    out.field_velocity_y.clear();
    out.field_density.clear();
    out.field_inside.clear();
  }
  out.snapshot_strain = raw.snapshot_strain;
  out.snapshot_nodes = raw.snapshot_nodes;
  if (!raw.field_strain.empty()) {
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
  }
  out.wall_seconds = raw.wall_seconds;
  out.cpu_seconds = raw.cpu_seconds;
  out.threads = raw.threads;
  out.populations = raw.populations;
  out.simulated_by = raw.simulated_by;
  return out;
}

}  // namespace rbc::io
