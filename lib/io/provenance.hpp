#pragma once
// Where a file came from: the code version (git), the command that wrote it and when.
#include <string>

#include <H5Cpp.h>

namespace rbc::io {

struct Provenance {
  std::string version;
  std::string command;
  std::string date;  ///< UTC, ISO 8601
};

Provenance provenance(int argc, const char* const* argv);
/// Writes the provenance as attributes of a group "provenance".
void write_provenance(H5::H5File& file, const Provenance& p);

}  // namespace rbc::io
