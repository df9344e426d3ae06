#include "io/output_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace rbc::io {

namespace fs = std::filesystem;

OutputFile::OutputFile(std::string path, bool overwrite)
    : path_(std::move(path)), partial_(path_ + ".partial") {
  if (path_.empty()) throw std::invalid_argument("no output path given");
  if (fs::exists(path_) && !overwrite)
    throw std::invalid_argument(path_ + ": exists (use --overwrite to replace it)");
  const fs::path dir = fs::path(path_).parent_path();
  if (!dir.empty() && !fs::is_directory(dir))
    throw std::invalid_argument(path_ + ": directory " + dir.string() + " does not exist");
  std::error_code ignored;
  fs::remove(partial_, ignored);  // a stale partial file from a killed run
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(partial_, ignored);
  }
}

void OutputFile::commit() {
  fs::rename(partial_, path_);
  committed_ = true;
}

}  // namespace rbc::io
