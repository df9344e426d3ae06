#pragma once
// Where a file came from: the code version (git), the command that wrote it and when, and how
// the writing build stores the lattice populations (a float build's runs are told apart).
#include <string>

#include <H5Cpp.h>

namespace rbc::io {

/// How this build stores the populations (cmake -DRBC_FLOAT=ON: "float").
#ifdef RBC_FLOAT_POPULATIONS
inline constexpr const char* build_populations = "float";
#else
inline constexpr const char* build_populations = "double";
#endif

struct Provenance {
  std::string version;
  std::string command;
  std::string date;  ///< UTC, ISO 8601
  std::string populations = build_populations;  ///< "double" or "float"
};

/// The git description of the code this binary was built from ("-dirty" where lib/, stages/ or
/// the build files differ from the commit). Defined in provenance.cpp alone, the one file that
/// reads the generated version header, so that a commit recompiles one file, not every stage.
const char* code_version();

Provenance provenance(int argc, const char* const* argv);
/// Writes the provenance as attributes of a group "provenance".
void write_provenance(H5::H5File& file, const Provenance& p);

}  // namespace rbc::io
