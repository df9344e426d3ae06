#include "io/provenance.hpp"

#include <chrono>
#include <ctime>

#include "io/hdf5_file.hpp"
#include "rbc_version.hpp"

namespace rbc::io {

const char* code_version() { return git_version; }

Provenance provenance(int argc, const char* const* argv) {
  Provenance p;
  p.version = code_version();
  for (int i = 0; i < argc; ++i) {
    if (i) p.command += ' ';
    p.command += argv[i];
  }
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.date = text;
  return p;
}

void write_provenance(H5::H5File& file, const Provenance& p) {
  H5::Group group = file.createGroup("provenance");
  write_attribute(group, "version", p.version);
  write_attribute(group, "command", p.command);
  write_attribute(group, "date", p.date);
  write_attribute(group, "populations", p.populations);
}

}  // namespace rbc::io
