// locosim — results written to an HDF5 file.
// Owns: one HDF5 file per run. Every channel becomes a chunked, extendible dataset
// ((n_steps) or (n_steps × columns)) with "units" and "description" attributes. Rows are
// buffered and written a block at a time by a background thread, so the run and the file
// I/O overlap. The file is written to a temporary file of its own, "<path>.XXXXXX.partial"
// (io/output_target.h), renamed over <path> only by commit(); a writer destroyed without
// commit() deletes it, so a failed or interrupted run never leaves a file that looks complete
// and never harms an earlier complete one. Every HDF5 failure, in the background thread too,
// reaches the caller as one OutputError ("writing <path>: <cause>"); HDF5 prints nothing.
// The HDF5 library is kept out of this header.
#pragma once

#include <memory>
#include <string>

#include "io/output_target.h"
#include "io/result_sink.h"

namespace locosim {

class Hdf5ResultWriter : public ResultSink {
 public:
  /// `rows_per_block` rows are buffered before a write (also the chunk length). Creates the
  /// temporary file; throws OutputError.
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

  /// Refuse, in begin(), a layout whose `rows` rows (8 bytes per column counted) would
  /// exceed `max_bytes`: a ConfigError with the numbers, before the first row. `what` names
  /// the setting that raises the limit in the message.
  void limitSize(long long rows, double max_bytes, std::string what);

  /// After a write failure (full disk) HDF5 can neither close the file nor clean up at exit
  /// without crashing, so such a file is left open. A command ending after an OutputError
  /// calls this: if a file was left open, the process ends here with `exit_code`, stdio
  /// flushed (the temporary file's name is already removed); otherwise it returns.
  static void exitIfFileAbandoned(int exit_code);

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return output_.temporaryPath(); }

 private:
  struct File;

  std::string path_;
  OutputFile output_;
  int rows_per_block_;
  long long limit_rows_ = -1;
  double limit_bytes_ = 0.0;
  std::string limit_option_;
  std::unique_ptr<File> file_;
  bool committed_ = false;
};

}  // namespace locosim
