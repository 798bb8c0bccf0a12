// locosim — HDF5 result writer (see hdf5_result_writer.h).
#include "io/hdf5_result_writer.h"

#include <H5Cpp.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

namespace locosim {

struct Hdf5ResultWriter::File {
  H5::H5File h5;
  ChannelLayout layout;
  std::vector<H5::DataSet> datasets;
  std::set<std::string> groups{"/"};
  std::vector<double> block;        // row size × rows_per_block, column-major: block[k·R + r]
  std::vector<double> column_block; // a multi-column channel's part of the block, row-major
  std::vector<std::uint8_t> byte_block;
  std::vector<std::int32_t> int_block;
  hsize_t rows_in_block = 0;
  hsize_t rows_written = 0;

  H5::Group openGroup(const std::string& path) {
    if (path.empty() || path == "/") return h5.openGroup("/");
    std::string partial;
    std::size_t start = 1;
    while (start <= path.size()) {
      const std::size_t end = path.find('/', start);
      partial = path.substr(0, end == std::string::npos ? path.size() : end);
      if (!groups.count(partial)) {
        h5.createGroup(partial);
        groups.insert(partial);
      }
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return h5.openGroup(path);
  }
};

namespace {

void writeStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute attribute = object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  const char* text = value.c_str();
  attribute.write(type, &text);
}

const H5::PredType& nativeType(ChannelType type) {
  switch (type) {
    case ChannelType::UInt8: return H5::PredType::NATIVE_UINT8;
    case ChannelType::Int32: return H5::PredType::NATIVE_INT32;
    case ChannelType::Float64: break;
  }
  return H5::PredType::NATIVE_DOUBLE;
}

std::string parentOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

}  // namespace

Hdf5ResultWriter::Hdf5ResultWriter(std::string path, int rows_per_block)
    : path_(std::move(path)), rows_per_block_(rows_per_block) {
  H5::Exception::dontPrint();
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  file_ = std::make_unique<File>();
  try {
    file_->h5 = H5::H5File(temporaryPath(), H5F_ACC_TRUNC);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot create result file " + temporaryPath() + ": " + e.getDetailMsg());
  }
}

Hdf5ResultWriter::~Hdf5ResultWriter() {
  if (committed_ || !file_) return;
  try {
    file_->datasets.clear();
    file_->h5.close();
  } catch (...) {
  }
  std::remove(temporaryPath().c_str());
}

void Hdf5ResultWriter::begin(const ChannelLayout& layout) {
  File& f = *file_;
  f.layout = layout;
  f.block.assign(static_cast<std::size_t>(rows_per_block_) * layout.rowSize(), 0.0);
  for (const ChannelSpec& spec : layout.channels()) {
    f.openGroup(parentOf(spec.path));
    const int rank = spec.columns == 1 ? 1 : 2;
    const hsize_t dims[2] = {0, static_cast<hsize_t>(spec.columns)};
    const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(spec.columns)};
    const hsize_t chunk[2] = {static_cast<hsize_t>(rows_per_block_), static_cast<hsize_t>(spec.columns)};
    H5::DataSpace space(rank, dims, max_dims);
    H5::DSetCreatPropList properties;
    properties.setChunk(rank, chunk);
    properties.setFillTime(H5D_FILL_TIME_NEVER);  // every chunk is written whole: no fill pass
    H5::DataSet dataset = f.h5.createDataSet(spec.path, nativeType(spec.type), space, properties);
    writeStringAttribute(dataset, "units", spec.unit);
    writeStringAttribute(dataset, "description", spec.description);
    f.datasets.push_back(dataset);
  }
}

void Hdf5ResultWriter::appendRow(const double* row) {
  File& f = *file_;
  const int size = f.layout.rowSize();
  double* column = f.block.data() + f.rows_in_block;
  for (int k = 0; k < size; ++k, column += rows_per_block_) *column = row[k];
  if (++f.rows_in_block == static_cast<hsize_t>(rows_per_block_)) flush();
}

void Hdf5ResultWriter::flush() {
  File& f = *file_;
  if (f.rows_in_block == 0) return;
  const hsize_t R = static_cast<hsize_t>(rows_per_block_);
  for (std::size_t c = 0; c < f.datasets.size(); ++c) {
    const ChannelSpec& spec = f.layout.channels()[c];
    const double* first = f.block.data() + static_cast<std::size_t>(f.layout.offset(c)) * R;
    const hsize_t columns = static_cast<hsize_t>(spec.columns);
    const std::size_t count = f.rows_in_block * columns;
    const double* values = first;  // a one-column channel is already contiguous
    if (columns > 1) {
      f.column_block.resize(count);
      for (hsize_t r = 0; r < f.rows_in_block; ++r)
        for (hsize_t k = 0; k < columns; ++k) f.column_block[r * columns + k] = first[k * R + r];
      values = f.column_block.data();
    }

    const int rank = spec.columns == 1 ? 1 : 2;
    const hsize_t new_dims[2] = {f.rows_written + f.rows_in_block, columns};
    const hsize_t start[2] = {f.rows_written, 0};
    const hsize_t extent[2] = {f.rows_in_block, columns};
    H5::DataSet& dataset = f.datasets[c];
    dataset.extend(new_dims);
    H5::DataSpace file_space = dataset.getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, extent, start);
    H5::DataSpace memory_space(rank, extent);
    switch (spec.type) {
      case ChannelType::Float64:
        dataset.write(values, H5::PredType::NATIVE_DOUBLE, memory_space, file_space);
        break;
      case ChannelType::UInt8:
        f.byte_block.assign(values, values + count);
        dataset.write(f.byte_block.data(), H5::PredType::NATIVE_UINT8, memory_space, file_space);
        break;
      case ChannelType::Int32:
        f.int_block.assign(values, values + count);
        dataset.write(f.int_block.data(), H5::PredType::NATIVE_INT32, memory_space, file_space);
        break;
    }
  }
  f.rows_written += f.rows_in_block;
  f.rows_in_block = 0;
}

void Hdf5ResultWriter::setAttribute(const std::string& group, const std::string& name, const std::string& value) {
  H5::Group g = file_->openGroup(group);
  writeStringAttribute(g, name, value);
}

void Hdf5ResultWriter::setAttribute(const std::string& group, const std::string& name,
                                    const std::vector<double>& value, const std::string& unit) {
  H5::Group g = file_->openGroup(group);
  const hsize_t dims[1] = {value.size()};
  H5::DataSpace space = value.size() == 1 ? H5::DataSpace(H5S_SCALAR) : H5::DataSpace(1, dims);
  H5::Attribute attribute = g.createAttribute(name, H5::PredType::NATIVE_DOUBLE, space);
  attribute.write(H5::PredType::NATIVE_DOUBLE, value.data());
  if (!unit.empty()) writeStringAttribute(g, name + "_units", unit);
}

void Hdf5ResultWriter::commit() {
  flush();
  file_->datasets.clear();
  file_->h5.close();
  // Remove an older result first: renaming over an existing file makes ext4 flush the new
  // one to disk synchronously (auto_da_alloc), which costs more than the whole run.
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
  std::filesystem::rename(temporaryPath(), path_);
  committed_ = true;
}

}  // namespace locosim
