// The ParaView sidecar (io/xdmf.hpp): rbc-simulate writes raw.xdmf beside raw.h5; every
// dataset it names exists in raw.h5 with the stated shape and type, every hyperslab selects one
// existing row of the shape it declares, one grid per snapshot at its strain, and the membrane
// loops are closed and lie in the channel. (That ParaView 5.11 reads it so, velocity profile
// and hematocrit included, was checked by hand: docs/analysis.md.)
#include <H5Cpp.h>

#include <regex>

#include "io/run_files.hpp"
#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

std::vector<hsize_t> numbers(const std::string& text) {
  std::vector<hsize_t> out;
  std::istringstream in(text);
  for (hsize_t v = 0; in >> v;) out.push_back(v);
  return out;
}

hsize_t product(const std::vector<hsize_t>& v) {
  hsize_t p = 1;
  for (const hsize_t x : v) p *= x;
  return p;
}

TEST_F(Pipeline, TheXdmfSidecarDescribesRawH5) {
  write("scene.toml", "[cells]\nhematocrit = 0.2\n[flow]\ncapillary = 9.0\nreynolds = 1.0\n"
                      "[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 2.0\noutput_every = 0.05\n"
                      "snapshot_every = 0.5\nfield_every = 0.75\n");
  ASSERT_EQ(run("rbc-init", "scene.toml -o init.h5").status, 0);
  const Result sim = run("rbc-simulate", "init.h5 -o raw.h5 --quiet");
  ASSERT_EQ(sim.status, 0) << sim.err;
  ASSERT_TRUE(fs::exists(dir / "raw.xdmf"));
  const std::string xml = read("raw.xdmf");
  const io::RawSeries raw = io::read_raw((dir / "raw.h5").string());
  const units::LatticeParameters& p = raw.header.parameters;
  H5::Exception::dontPrint();
  const H5::H5File h5((dir / "raw.h5").string(), H5F_ACC_RDONLY);

  // Every heavy dataset named: present, of the stated shape and type.
  const std::regex heavy(
      R"re(<DataItem Format="HDF" NumberType="(\w+)" Precision="(\d)" Dimensions="([\d ]+)">([^:<]+):([^<]+)</DataItem>)re");
  int named = 0;
  for (std::sregex_iterator m(xml.begin(), xml.end(), heavy), end; m != end; ++m, ++named) {
    EXPECT_EQ((*m)[4], "raw.h5");
    const std::string path = (*m)[5];
    ASSERT_TRUE(h5.nameExists(path)) << path;
    const H5::DataSet d = h5.openDataSet(path);
    std::vector<hsize_t> dims(static_cast<std::size_t>(d.getSpace().getSimpleExtentNdims()));
    d.getSpace().getSimpleExtentDims(dims.data());
    EXPECT_EQ(dims, numbers((*m)[3])) << path;
    EXPECT_EQ(d.getDataType().getSize(), std::stoul((*m)[2])) << path;
    EXPECT_EQ(d.getTypeClass() == H5T_INTEGER ? "Int" : "Float", (*m)[1].str()) << path;
  }
  // Four field attributes per field snapshot, a geometry and a topology per membrane snapshot.
  EXPECT_EQ(named, static_cast<int>(4 * raw.field_strain.size() + 2 * raw.snapshot_strain.size()));

  // Every hyperslab: one existing row, read as the declared shape of the same size.
  const std::regex slab(
      R"re(<DataItem ItemType="HyperSlab" Dimensions="([\d ]+)" Type="HyperSlab">\s*<DataItem Dimensions="3 2" Format="XML">([\d ]+)</DataItem>\s*<DataItem Format="HDF" NumberType="\w+" Precision="\d" Dimensions="([\d ]+)">)re");
  int slabs = 0;
  for (std::sregex_iterator m(xml.begin(), xml.end(), slab), end; m != end; ++m, ++slabs) {
    const std::vector<hsize_t> shape = numbers((*m)[1]), select = numbers((*m)[2]), dims = numbers((*m)[3]);
    ASSERT_EQ(select.size(), 6u);
    ASSERT_EQ(dims.size(), 2u);
    EXPECT_LT(select[0], dims[0]);                           // start row exists
    EXPECT_EQ(select[1], 0u);                                // whole row
    EXPECT_EQ(select[4], 1u);                                // one row
    EXPECT_EQ(select[5], dims[1]);                           // all of it
    EXPECT_EQ(product(shape), dims[1]) << (*m)[1];
  }
  EXPECT_EQ(slabs, static_cast<int>(4 * raw.field_strain.size() + raw.snapshot_strain.size()));

  // One grid per snapshot, at its strain; the field mesh is the lattice.
  const std::regex grid(R"re(<Grid Name="(fields|membranes) (\d+)" GridType="Uniform">\s*<Time Value="([^"]+)"/>)re");
  std::size_t fields = 0, membranes = 0;
  for (std::sregex_iterator m(xml.begin(), xml.end(), grid), end; m != end; ++m) {
    const bool field = (*m)[1] == "fields";
    const std::size_t k = std::stoul((*m)[2]);
    const std::vector<double>& at = field ? raw.field_strain : raw.snapshot_strain;
    ASSERT_LT(k, at.size());
    EXPECT_DOUBLE_EQ(std::stod((*m)[3]), at[k]);
    ++(field ? fields : membranes);
  }
  EXPECT_EQ(fields, raw.field_strain.size());
  EXPECT_EQ(membranes, raw.snapshot_strain.size());
  EXPECT_NE(xml.find("TopologyType=\"3DCoRectMesh\" Dimensions=\"1 " + std::to_string(p.ny) + " " +
                     std::to_string(p.nx) + "\""),
            std::string::npos);

  // Closed loops over each cell's nodes; every cell's centroid inside the channel.
  const auto n = static_cast<std::size_t>(p.nodes_per_cell);
  std::vector<int> loops(raw.cells() * (n + 1));
  h5.openDataSet("/snapshots/loops").read(loops.data(), H5::PredType::NATIVE_INT);
  for (std::size_t c = 0; c < raw.cells(); ++c) {
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(loops[c * (n + 1) + k], static_cast<int>(c * n + k));
    EXPECT_EQ(loops[c * (n + 1) + n], static_cast<int>(c * n));
  }
  const H5::DataSet moved = h5.openDataSet("/snapshots/nodes_in_channel");
  std::vector<double> xy(raw.snapshot_nodes.size());
  moved.read(xy.data(), H5::PredType::NATIVE_DOUBLE);
  for (std::size_t first = 0; first < xy.size(); first += 2 * n) {
    double centroid = 0;
    for (std::size_t k = 0; k < n; ++k) centroid += xy[first + 2 * k] / static_cast<double>(n);
    EXPECT_GE(centroid, -1e-3);
    EXPECT_LT(centroid, p.nx + 1e-3);
    // The same shape as the unwrapped snapshot, shifted by whole channel lengths.
    const double shift = xy[first] - raw.snapshot_nodes[first];
    EXPECT_NEAR(std::remainder(shift, p.nx), 0.0, 1e-3);
  }
}

}  // namespace
}  // namespace rbc::pipeline
