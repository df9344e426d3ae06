#pragma once
// Small HDF5 helpers: typed attributes and datasets that grow along their first axis
// (chunked, unlimited), so a run file is always a valid HDF5 file up to its last flush.
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbc::io {

void write_attribute(H5::H5Object& object, const std::string& name, const std::string& value);
void write_attribute(H5::H5Object& object, const std::string& name, double value);
std::string read_string_attribute(const H5::H5Object& object, const std::string& name);
double read_double_attribute(const H5::H5Object& object, const std::string& name);

/// A dataset of rows of `width` doubles (width 1: a plain series), extended one row at a time;
/// stored as `stored` (e.g. NATIVE_FLOAT for pictures of fields, converted by HDF5 on write).
class GrowingDataset {
 public:
  GrowingDataset(H5::Group& group, const std::string& name, hsize_t width,
                 const H5::PredType& stored = H5::PredType::NATIVE_DOUBLE);
  void append(const double* row);
  void append(double value) { append(&value); }
  hsize_t rows() const { return rows_; }

 private:
  H5::DataSet dataset_;
  hsize_t width_;
  hsize_t rows_ = 0;
};

/// Reads a whole 1D dataset, or a 2D one row-major with its row width in `width`.
std::vector<double> read_dataset(const H5::Group& group, const std::string& name,
                                 hsize_t* width = nullptr);

/// Opens an HDF5 file of ours for reading: the root attribute "format" must equal `format`.
/// Missing, foreign or corrupt files throw std::invalid_argument with a one-line reason.
H5::H5File open_ours(const std::string& path, const std::string& format);

}  // namespace rbc::io
