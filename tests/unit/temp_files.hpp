#pragma once
// A fresh directory per test (named after it, removed afterwards) to write input files into.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace rbc::testing {

struct TempFiles {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("rbc_unit_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  TempFiles() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~TempFiles() { std::filesystem::remove_all(dir); }
  TempFiles(const TempFiles&) = delete;
  TempFiles& operator=(const TempFiles&) = delete;
  /// Writes `text` to dir/name (creating its folders); returns the full path.
  std::string write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

}  // namespace rbc::testing
