#include "io/xdmf.hpp"

#include <fmt/format.h>

namespace rbc::io {
namespace {

/// Row `row` of the dataset `path` (rows x width floats) read as an array of `shape` (ParaView
/// takes the shape from here: it must be the mesh's, "1 ny nx" for a field, "nodes 2" for XY).
std::string row_of(const std::string& h5, const std::string& path, std::size_t row,
                   std::size_t rows, std::size_t width, const std::string& shape) {
  return fmt::format(
      "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{s}\" Type=\"HyperSlab\">\n"
      "  <DataItem Dimensions=\"3 2\" Format=\"XML\">{r} 0 1 1 1 {w}</DataItem>\n"
      "  <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"4\" Dimensions=\"{n} {w}\">"
      "{h}:{d}</DataItem>\n"
      "</DataItem>\n",
      fmt::arg("s", shape), fmt::arg("w", width), fmt::arg("r", row), fmt::arg("n", rows),
      fmt::arg("h", h5), fmt::arg("d", path));
}

}  // namespace

std::string xdmf_text(const RawSeries& s, const std::string& h5) {
  const units::LatticeParameters& p = s.header.parameters;
  std::string out =
      "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"2.0\">\n<Domain>\n";
  const std::size_t snapshots = s.field_strain.size();
  if (snapshots > 0) {
    const auto size = static_cast<std::size_t>(p.nx) * static_cast<std::size_t>(p.ny);
    out += "<Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < snapshots; ++k) {
      out += fmt::format(
          "<Grid Name=\"fields {}\" GridType=\"Uniform\">\n<Time Value=\"{}\"/>\n"
          "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"1 {} {}\"/>\n"
          "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
          "  <DataItem Format=\"XML\" NumberType=\"Float\" Dimensions=\"3\">0 0.5 0.5</DataItem>\n"
          "  <DataItem Format=\"XML\" NumberType=\"Float\" Dimensions=\"3\">1 1 1</DataItem>\n"
          "</Geometry>\n",
          k, s.field_strain[k], p.ny, p.nx);
      for (const char* name : {"velocity_x", "velocity_y", "density", "inside"})
        out += fmt::format("<Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">\n{}"
                           "</Attribute>\n",
                           name, row_of(h5, fmt::format("/fields/{}", name), k, snapshots, size,
                                  fmt::format("1 {} {}", p.ny, p.nx)));
      out += "</Grid>\n";
    }
    out += "</Grid>\n";
  }
  const std::size_t shots = s.snapshot_strain.size();
  if (shots > 0 && s.cells() > 0) {
    const auto per_cell = static_cast<std::size_t>(p.nodes_per_cell);
    const std::size_t nodes = s.cells() * per_cell;
    out += "<Grid Name=\"membranes\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < shots; ++k)
      out += fmt::format(
          "<Grid Name=\"membranes {}\" GridType=\"Uniform\">\n<Time Value=\"{}\"/>\n"
          "<Topology TopologyType=\"Polyline\" NodesPerElement=\"{}\" NumberOfElements=\"{}\">\n"
          "  <DataItem Format=\"HDF\" NumberType=\"Int\" Precision=\"4\" Dimensions=\"{} {}\">"
          "{}:/snapshots/loops</DataItem>\n</Topology>\n"
          "<Geometry GeometryType=\"XY\">\n{}</Geometry>\n</Grid>\n",
          k, s.snapshot_strain[k], per_cell + 1, s.cells(), s.cells(), per_cell + 1, h5,
          row_of(h5, "/snapshots/nodes_in_channel", k, shots, 2 * nodes, fmt::format("{} 2", nodes)));
    out += "</Grid>\n";
  }
  out += "</Domain>\n</Xdmf>\n";
  return out;
}

}  // namespace rbc::io
