// Run files: round trip, and refusal of missing, foreign and corrupt files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/output_file.hpp"
#include "io/run_files.hpp"

namespace rbc::io {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("rbc_io_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

CaseHeader header() {
  CaseHeader h;
  h.scene_text = "# a comment kept verbatim\n[flow]\ncapillary = 9.0\n";
  h.scene = units::parse_scene(h.scene_text, "x");
  h.parameters = units::derive(h.scene);
  return h;
}

TEST(RunFiles, InitAndRawRoundTrip) {
  H5::Exception::dontPrint();
  TempDir dir;
  const std::string init = (dir.path / "init.h5").string();
  write_init(init, header(), {"v", "cmd", "date"}, {});
  const CaseHeader back = read_init(init);
  EXPECT_EQ(back.scene_text, header().scene_text);
  EXPECT_EQ(back.parameters.ny, 60);

  const std::string raw = (dir.path / "raw.h5").string();
  {
    RawSeries w;
    w.header = back;
    for (int r = 0; r < 3; ++r)
      w.append({double(r), 0.1 * r, 1e-3 * r, 14400.0, 0.01, std::vector<double>(60, r), {}});
    write_raw(raw, w, {"v", "cmd", "date"});
  }
  const RawSeries s = read_raw(raw);
  ASSERT_EQ(s.rows(), 3u);
  EXPECT_DOUBLE_EQ(s.strain[2], 0.2);
  EXPECT_DOUBLE_EQ(s.velocity_profile[2 * 60 + 5], 2.0);
  EXPECT_THROW(read_init(raw), std::invalid_argument);  // a raw file is not an init file
}

TEST(RunFiles, CellsRoundTrip) {
  H5::Exception::dontPrint();
  TempDir dir;
  CaseHeader h;
  h.scene_text = "[cells]\ncount = 1\n";
  h.scene = units::parse_scene(h.scene_text, "x");
  h.parameters = units::derive(h.scene);
  const auto n = static_cast<std::size_t>(h.parameters.nodes_per_cell);
  std::vector<membrane::Vec2> nodes(n);
  for (std::size_t k = 0; k < n; ++k) nodes[k] = {1.0 * static_cast<double>(k), 2.5};
  const std::string init = (dir.path / "init.h5").string();
  write_init(init, h, {"v", "c", "d"}, nodes);
  EXPECT_EQ(read_initial_nodes(init), nodes);
  EXPECT_THROW(write_init(init, h, {"v", "c", "d"}, {}), std::logic_error);

  const std::string raw = (dir.path / "raw.h5").string();
  {
    RawSeries w;
    w.header = h;
    observe::CellSample c{{1.0}, {2.0}, {3.0}, {4.0}, {5.0}, {6.0}, 1e-4, 2e-3,
                          std::vector<double>(60, 0.25), {{0}, 1, 0.0, 1.0}, 0.0, 3.0};
    w.append({0.0, 0.0, 1e-3, 14400.0, 0.01, std::vector<double>(60, 1.0), c});
    w.append_snapshot(0.0, nodes);
    EXPECT_THROW(w.append({0.0, 0.0, 1e-3, 14400.0, 0.01, std::vector<double>(60, 1.0), {}}),
                 std::logic_error);  // a row without its cells
    write_raw(raw, w, {"v", "c", "d"});
  }
  const RawSeries s = read_raw(raw);
  ASSERT_EQ(s.rows(), 1u);
  EXPECT_EQ(s.cell_angle, std::vector<double>{5.0});
  EXPECT_EQ(s.perimeter_drift, std::vector<double>{2e-3});
  EXPECT_DOUBLE_EQ(s.concentration_profile[59], 0.25);
  EXPECT_EQ(s.crossings, std::vector<double>{3.0});
  ASSERT_EQ(s.snapshot_nodes.size(), 2 * n);
  EXPECT_DOUBLE_EQ(s.snapshot_nodes[2 * 3], 3.0);
  EXPECT_DOUBLE_EQ(s.snapshot_nodes[2 * 3 + 1], 2.5);
  {  // a file of another format version (an older build's) is refused, with the reason
    H5::H5File f(raw, H5F_ACC_RDWR);
    f.removeAttr("format_version");
    write_attribute(f, "format_version", run_file_version - 1);
  }
  try {
    read_raw(raw);
    FAIL() << "an old file was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("format version"), std::string::npos) << e.what();
  }
}

TEST(RunFiles, RefusesMissingForeignAndCorruptFiles) {
  H5::Exception::dontPrint();
  TempDir dir;
  EXPECT_THROW(read_init((dir.path / "none.h5").string()), std::invalid_argument);
  const std::string text = (dir.path / "text.h5").string();
  std::ofstream(text) << "not hdf5";
  EXPECT_THROW(read_init(text), std::invalid_argument);
  const std::string foreign = (dir.path / "foreign.h5").string();
  H5::H5File(foreign, H5F_ACC_TRUNC).close();
  try {
    read_raw(foreign);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not an rbc2d"), std::string::npos) << e.what();
  }
  // A truncated copy of a good file.
  const std::string good = (dir.path / "good.h5").string();
  write_init(good, header(), {"v", "c", "d"}, {});
  const auto size = fs::file_size(good);
  fs::copy_file(good, dir.path / "cut.h5");
  fs::resize_file(dir.path / "cut.h5", size / 2);
  EXPECT_THROW(read_init((dir.path / "cut.h5").string()), std::invalid_argument);
}

TEST(OutputFile, NeverOverwritesUnlessAsked) {
  TempDir dir;
  const std::string path = (dir.path / "out.txt").string();
  std::ofstream(path) << "precious";
  EXPECT_THROW(OutputFile(path, false), std::invalid_argument);
  {
    OutputFile o(path, true);
    std::ofstream(o.partial()) << "half";
  }  // not committed: the old file stays, the partial one is gone
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "precious");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_THROW(OutputFile((dir.path / "no/such/dir/x").string(), false), std::invalid_argument);
}

TEST(OutputFile, CommitPutsTheWholeFileInPlaceAndRefusesAMissingOne) {
  TempDir dir;
  const std::string path = (dir.path / "out.txt").string();
  {
    OutputFile o(path, false);
    std::ofstream(o.partial()) << "complete";
    o.commit();
  }  // committed: the destructor leaves it
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "complete");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  // Nothing written aside: nothing to flush or rename, and the old file stays.
  OutputFile nothing(path, true);
  EXPECT_THROW(nothing.commit(), std::runtime_error);
  EXPECT_TRUE(fs::exists(path));
}

}  // namespace
}  // namespace rbc::io
