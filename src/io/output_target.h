// locosim — where a command's result files go, and how they get there safely.
// Owns: the checks made before a run on every path a command will write (exit 2 with the
// path and the reason), the uniquely named temporary file each result is written to, and
// the rename that publishes it. The rules (docs/results.md, "Writing, and files that look
// complete"):
//  * a target that exists must be a regular file (or a symlink to one); a directory, a
//    device, a FIFO or a socket is refused, never replaced;
//  * a target that is one of the run's input files (same st_dev/st_ino, whatever the
//    spelling or symlink) is refused;
//  * the result is written to "<target>.XXXXXX.partial" in the target's directory, created
//    exclusively (O_CREAT|O_EXCL), so two writers never share a temporary file;
//  * only a complete result is renamed over the target (rename(2): atomic, and nothing is
//    removed first), so an earlier complete file survives any failure; an unfinished
//    temporary file is removed.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/input_file.h"

namespace locosim {

/// A result file that could not be written: "writing <file>: <cause>" (exit 1).
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& file, const std::string& cause);
};


/// How a missing directory of a target is handled.
enum class MissingDirectory {
  Refuse,  ///< the directory must exist (a path the user gave)
  Create,  ///< created with its parents (the default results/ directory)
};

/// Checks that `path` may be written: not empty, not an existing non-regular file, not one
/// of `inputs`, its directory existing (or created, per `missing`). `option` names the
/// command-line option in messages (e.g. "-o"). Throws ConfigError.
void checkOutputTarget(const std::string& path, const std::vector<InputFile>& inputs,
                       MissingDirectory missing = MissingDirectory::Refuse, const std::string& option = "-o");

/// Checks an output directory (`compare -o DIR`, `study -o DIR`): not empty, a directory if
/// it exists; a missing one is created if its parent exists (or with its parents, per
/// `missing`). Throws ConfigError.
void checkOutputDirectory(const std::string& dir, MissingDirectory missing, const std::string& option = "-o");

/// One result file being written: a temporary file of its own beside the target, renamed
/// over the target by commit(), removed by the destructor otherwise.
class OutputFile {
 public:
  /// Creates the temporary file exclusively. Throws OutputError.
  explicit OutputFile(std::string target);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& target() const { return target_; }
  /// "<target>.XXXXXX.partial", created empty and owned by this object.
  const std::string& temporaryPath() const { return temporary_; }
  /// Writes `text` as the temporary file's whole content (for text results: CSV, Markdown).
  /// Throws OutputError if the write fails (full disk, file-size limit).
  void writeText(const std::string& text);
  /// Renames the temporary file over the target. Throws OutputError.
  void commit();
  /// Removes the temporary file (also done by the destructor unless committed).
  void discard();

 private:
  std::string target_;
  std::string temporary_;
  bool done_ = false;
};

/// `bytes` as "20 GB", "1.5 MB" (decimal units).
std::string formatBytes(double bytes);

}  // namespace locosim
