// locosim — results written to an HDF5 file.
// Owns: one HDF5 file per run. Every channel becomes a chunked, extendible dataset
// ((n_steps) or (n_steps × columns)) with "units" and "description" attributes. Rows are
// buffered and written a block at a time by a background thread, so the run and the file
// I/O overlap. The file is written under "<path>.partial" and
// renamed to <path> only by commit(); a writer destroyed without commit() deletes it, so a
// failed or interrupted run never leaves a file that looks complete. The HDF5 library is
// kept out of this header.
#pragma once

#include <memory>
#include <string>

#include "io/result_sink.h"

namespace locosim {

class Hdf5ResultWriter : public ResultSink {
 public:
  /// `rows_per_block` rows are buffered before a write (also the chunk length).
  explicit Hdf5ResultWriter(std::string path, int rows_per_block = 4096);
  ~Hdf5ResultWriter() override;
  Hdf5ResultWriter(const Hdf5ResultWriter&) = delete;
  Hdf5ResultWriter& operator=(const Hdf5ResultWriter&) = delete;

  void begin(const ChannelLayout& layout) override;
  void appendRow(const double* row) override;
  void setAttribute(const std::string& group, const std::string& name, const std::string& value) override;
  void setAttribute(const std::string& group, const std::string& name, const std::vector<double>& value,
                    const std::string& unit) override;
  void commit() override;

  const std::string& path() const { return path_; }
  std::string temporaryPath() const { return path_ + ".partial"; }

 private:
  struct File;

  std::string path_;
  int rows_per_block_;
  std::unique_ptr<File> file_;
  bool committed_ = false;
};

}  // namespace locosim
