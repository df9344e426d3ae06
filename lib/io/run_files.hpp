#pragma once
// The two HDF5 files of a case (DESIGN.md sec. 4-5):
//   init.h5  format "rbc2d-init": scene text verbatim, derived lattice parameters, provenance,
//            the initial cells (group "cells"; none in a cell-free scene).
//   raw.h5   format "rbc2d-raw": the same header, then chunked extendible time series in
//            group "series" (one row per output interval).
#include <memory>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "io/provenance.hpp"
#include "units/lattice_parameters.hpp"
#include "units/scene.hpp"

namespace rbc::io {

inline constexpr double run_file_version = 1;

/// What every run file starts with.
struct CaseHeader {
  std::string scene_text;  ///< verbatim
  units::Scene scene;
  units::LatticeParameters parameters;
};

void write_init(const std::string& path, const CaseHeader& header, const Provenance& p);
/// Reads init.h5; the scene is re-parsed and re-derived from its verbatim text.
CaseHeader read_init(const std::string& path);

/// One row of the channel time series.
struct SeriesRow {
  double step = 0;
  double strain = 0;
  double mean_velocity = 0;
  double mass = 0;
  double max_mach = 0;
  std::vector<double> velocity_profile;
};

class RawWriter {
 public:
  RawWriter(const std::string& path, const CaseHeader& header, const Provenance& p);
  void append(const SeriesRow& row);  // flushed to disk at once
  void close();

 private:
  H5::H5File file_;
  H5::Group series_;
  std::unique_ptr<GrowingDataset> step_, strain_, mean_velocity_, mass_, max_mach_, profile_;
  std::size_t profile_width_;
};

struct RawSeries {
  CaseHeader header;
  std::vector<double> step, strain, mean_velocity, mass, max_mach;
  std::vector<double> velocity_profile;  ///< rows x ny, row-major
  std::size_t rows() const { return step.size(); }
};

RawSeries read_raw(const std::string& path);

}  // namespace rbc::io
