#pragma once
// What every stage's main shares: --version (the commit and the results version); bad input
// and failed runs end in one line on stderr,
// "<stage>: <reason>", and a non-zero exit (1: bad input, 3: the run went wrong, 75: stopped
// on a signal after a checkpoint, to be resumed; 75 is EX_TEMPFAIL: try again later).
#include <CLI/CLI.hpp>
#include <H5Cpp.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>
#include <iostream>
#include <stdexcept>

#include "io/archive.hpp"
#include "io/provenance.hpp"
#include "run/simulate.hpp"

namespace rbc::run {

/// CLI check for a finite number >= 0 (CLI::NonNegativeNumber lets NaN through).
inline const CLI::Validator finite_non_negative(
    [](std::string& text) {
      try {
        const double v = std::stod(text);
        return std::isfinite(v) && v >= 0 ? std::string() : "must be a finite number >= 0, not " + text;
      } catch (const std::exception&) {
        return "must be a finite number >= 0, not " + text;
      }
    },
    "FLOAT>=0");

template <class Body>
int stage_main(const char* name, int argc, char** argv, CLI::App& app, Body&& body) {
  H5::Exception::dontPrint();
  app.set_version_flag("--version", std::string(name) + " " + io::code_version() + " (results version " +
                                        std::to_string(io::results_version) + ")");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  // A failure ends the program at once, its reason said: a file HDF5 could not close (a full
  // disk) would otherwise be flushed again by the library at exit, and crash there. Every
  // output is written aside and renamed, so nothing finished is lost by not unwinding further.
  const auto fail = [](int code) {
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(code);
  };
  try {
    body();
    return 0;
  } catch (const RunFailure& e) {
    std::cerr << name << ": run stopped at " << e.what() << "\n";
    fail(3);
  } catch (const Interrupted& e) {
    std::cerr << name << ": interrupted: " << e.what() << "; rerun with --resume to go on\n";
    fail(75);
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    fail(1);
  }
  return 1;
}

}  // namespace rbc::run
