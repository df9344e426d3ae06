#pragma once
// Runs the stage programs as a user would, in a scratch directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rbc::pipeline {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string err;  ///< stderr
  std::string out;  ///< stdout
};

class Pipeline : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() /
                 ("rbc_pipeline_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);
  }
  /// Runs bin/<program> with arguments (already shell-quoted as needed) from `dir`.
  Result run(const std::string& program, const std::string& args) const {
    const fs::path err = dir / "stderr.txt", out = dir / "stdout.txt";
    const std::string command = "cd '" + dir.string() + "' && '" RBC_BIN_DIR "/" + program +
                                "' " + args + " 2> '" + err.string() + "' > '" + out.string() + "'";
    const int raw = std::system(command.c_str());
    const auto text = [](const fs::path& p) {
      std::ifstream in(p);
      std::stringstream s;
      s << in.rdbuf();
      return s.str();
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text(err), text(out)};
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return name;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
};

inline std::string source(const std::string& relative) {
  return std::string(RBC_SOURCE_DIR) + "/" + relative;
}

}  // namespace rbc::pipeline
