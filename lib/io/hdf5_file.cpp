#include "io/hdf5_file.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace rbc::io {

namespace {
constexpr hsize_t compress_from = 4096;   ///< values: smaller tables are stored as they are
}  // namespace

void write_attribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

void write_attribute(H5::H5Object& object, const std::string& name, double value) {
  object.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}

std::string read_string_attribute(const H5::H5Object& object, const std::string& name) {
  if (!object.attrExists(name)) throw std::invalid_argument("missing attribute " + name);
  const H5::Attribute attribute = object.openAttribute(name);
  std::string value;
  attribute.read(attribute.getStrType(), value);
  return value;
}

double read_double_attribute(const H5::H5Object& object, const std::string& name) {
  if (!object.attrExists(name)) throw std::invalid_argument("missing attribute " + name);
  double value = 0.0;
  object.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &value);
  return value;
}

void write_dataset(H5::Group& group, const std::string& name, const std::vector<double>& values,
                   hsize_t width, const H5::PredType& stored) {
  if (width == 0 || values.size() % width != 0)
    throw std::logic_error("dataset " + name + ": values do not fill whole rows");
  const hsize_t dims[2] = {values.size() / width, width};
  const int rank = width == 1 ? 1 : 2;
  // Large tables (fields, membrane snapshots) are stored compressed: byte-shuffled floats of
  // smooth fields deflate to a fraction, which keeps the archive's extracts small.
  H5::DSetCreatPropList compressed;
  if (rank == 2 && values.size() >= compress_from) {
    const hsize_t chunk[2] = {std::max<hsize_t>(1, std::min<hsize_t>(dims[0], compress_from / width)), width};
    compressed.setChunk(2, chunk);
    compressed.setShuffle();
    compressed.setDeflate(4);
  }
  const H5::DataSet dataset = group.createDataSet(name, stored, H5::DataSpace(rank, dims), compressed);
  if (!values.empty()) dataset.write(values.data(), H5::PredType::NATIVE_DOUBLE);
}

void write_dataset(H5::Group& group, const std::string& name, const std::vector<int>& values,
                   hsize_t width) {
  if (width == 0 || values.size() % width != 0)
    throw std::logic_error("dataset " + name + ": values do not fill whole rows");
  const hsize_t dims[2] = {values.size() / width, width};
  const H5::DataSet dataset = group.createDataSet(name, H5::PredType::NATIVE_INT32,
                                                  H5::DataSpace(width == 1 ? 1 : 2, dims));
  if (!values.empty()) dataset.write(values.data(), H5::PredType::NATIVE_INT);
}

std::vector<double> read_dataset(const H5::Group& group, const std::string& name,
                                 hsize_t* width) {
  if (!group.nameExists(name)) throw std::invalid_argument("missing dataset " + name);
  const H5::DataSet dataset = group.openDataSet(name);
  const H5::DataSpace space = dataset.getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank < 1 || rank > 2) throw std::invalid_argument("dataset " + name + " has rank " +
                                                         std::to_string(rank));
  hsize_t dims[2] = {0, 1};
  space.getSimpleExtentDims(dims);
  if (width) *width = rank == 2 ? dims[1] : 1;
  std::vector<double> values(static_cast<std::size_t>(dims[0] * (rank == 2 ? dims[1] : 1)));
  if (!values.empty()) dataset.read(values.data(), H5::PredType::NATIVE_DOUBLE);
  return values;
}

H5::H5File open_ours(const std::string& path, const std::string& format) {
  if (!std::filesystem::exists(path)) throw std::invalid_argument(path + ": no such file");
  try {
    if (!H5::H5File::isHdf5(path)) throw std::invalid_argument(path + ": not an HDF5 file");
    H5::H5File file(path, H5F_ACC_RDONLY);
    if (!file.attrExists("format") || read_string_attribute(file, "format") != format)
      throw std::invalid_argument(path + ": not an rbc2d " + format + " file");
    return file;
  } catch (const H5::Exception& e) {
    throw std::invalid_argument(path + ": unreadable HDF5 file (" + e.getDetailMsg() + ")");
  }
}

std::string full_disk_hint(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::absolute(path, ec).parent_path();
  const fs::space_info space = fs::space(dir, ec);
  if (ec || space.available > (1u << 16)) return "";
  return "; the disk is full (" + std::to_string(space.available) + " bytes free in " + dir.string() +
         "): free some space and rerun (rbc-simulate --resume goes on from the last checkpoint)";
}

}  // namespace rbc::io
