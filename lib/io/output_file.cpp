#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

namespace {
// Flushes `path` (a file or a directory) to the disk; throws with the reason if it cannot. A
// file system that does not do fsync (EINVAL, ENOTSUP: some FUSE and special mounts) is not an
// error: there the rename is all there is, and refusing would lose the finished output.
void sync(const std::string& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || (::fsync(fd) != 0 && errno != EINVAL && errno != ENOTSUP)) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(what + ": cannot flush to disk (" + reason + ")");
  }
  ::close(fd);
}
}  // namespace

void OutputFile::commit() {
  // The contents reach the disk before the rename, and the rename before commit() returns: a
  // crash of the machine (not only of the process) leaves either the old file or the whole new
  // one, never a renamed but empty one, and a checkpoint reported written is on the disk.
  sync(partial_, partial_);
  fs::rename(partial_, path_);
  const fs::path dir = fs::path(path_).parent_path();
  sync(dir.empty() ? "." : dir.string(), path_);
  committed_ = true;
}

}  // namespace rbc::io
