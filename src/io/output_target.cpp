// locosim — output targets and temporary result files (see output_target.h).
#include "io/output_target.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/errors.h"

namespace locosim {
namespace {

namespace fs = std::filesystem;

std::string kindOf(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

std::string directoryOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

}  // namespace

OutputError::OutputError(const std::string& file, const std::string& cause)
    : std::runtime_error("writing " + file + ": " + cause) {}

void checkOutputTarget(const std::string& path, const std::vector<InputFile>& inputs, MissingDirectory missing,
                       const std::string& option) {
  if (path.empty()) throw ConfigError(option + ": the output path is empty; give a file name, e.g. results/run.h5");
  std::error_code error;
  const fs::file_status status = fs::status(path, error);  // follows symlinks
  if (fs::exists(status)) {
    if (status.type() == fs::file_type::directory)
      throw ConfigError(option + " " + path + ": is a directory; " + option + " must name a file (e.g. " +
                        (fs::path(path) / "run.h5").string() + ")");
    if (status.type() != fs::file_type::regular)
      throw ConfigError(option + " " + path + ": is " + kindOf(status) +
                        ", not a regular file; refusing to replace it (choose a file name)");
    for (const InputFile& input : inputs) {
      std::error_code ignored;
      if (fs::equivalent(path, input.path, ignored))
        throw ConfigError(option + " " + path + ": is the run's " + input.role + " " + input.path +
                          "; refusing to overwrite an input (choose another output file)");
    }
  } else if (path.back() == '/') {
    throw ConfigError(option + " " + path + ": names a directory; " + option + " must name a file");
  }
  const std::string dir = directoryOf(path);
  const fs::file_status dir_status = fs::status(dir, error);
  if (!fs::exists(dir_status)) {
    if (missing == MissingDirectory::Refuse)
      throw ConfigError(option + " " + path + ": directory " + dir + " does not exist (create it first)");
    fs::create_directories(dir, error);
    if (error) throw ConfigError(option + " " + path + ": cannot create directory " + dir + ": " + error.message());
  } else if (dir_status.type() != fs::file_type::directory) {
    throw ConfigError(option + " " + path + ": " + dir + " is not a directory");
  }
}

void checkOutputDirectory(const std::string& dir, MissingDirectory missing, const std::string& option) {
  if (dir.empty()) throw ConfigError(option + ": the output directory is empty; give a directory, e.g. results");
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);
  if (fs::exists(status)) {
    if (status.type() != fs::file_type::directory)
      throw ConfigError(option + " " + dir + ": is " + (status.type() == fs::file_type::regular ? std::string("a file")
                                                                                               : kindOf(status)) +
                        ", not a directory");
    return;
  }
  if (missing == MissingDirectory::Refuse) {
    const std::size_t last = dir.find_last_not_of('/');
    const std::string trimmed = last == std::string::npos ? dir : dir.substr(0, last + 1);
    const std::string above = directoryOf(trimmed);
    if (!fs::is_directory(above, error))
      throw ConfigError(option + " " + dir + ": directory " + above + " does not exist (create it first)");
    fs::create_directory(trimmed, error);
  } else {
    fs::create_directories(dir, error);
  }
  if (error) throw ConfigError(option + " " + dir + ": cannot create the directory: " + error.message());
}

OutputFile::OutputFile(std::string target) : target_(std::move(target)) {
  const std::string suffix = ".partial";
  std::vector<char> name(target_.begin(), target_.end());
  const std::string pattern = ".XXXXXX" + suffix;
  name.insert(name.end(), pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));  // O_CREAT|O_EXCL, mode 0600
  if (fd < 0) throw OutputError(target_, std::strerror(errno));
  ::fchmod(fd, 0644 & ~[] { const mode_t m = ::umask(0); ::umask(m); return m; }());
  ::close(fd);
  temporary_ = name.data();
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::writeText(const std::string& text) {
  std::ofstream out(temporary_, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw OutputError(target_, "the write failed (disk full or file too large?)");
}

void OutputFile::commit() {
  if (done_) return;
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const std::string cause = std::strerror(errno);
    discard();
    throw OutputError(target_, cause);
  }
  done_ = true;
}

void OutputFile::discard() {
  if (done_) return;
  ::unlink(temporary_.c_str());
  done_ = true;
}

std::string formatBytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 5) {
    bytes /= 1000.0;
    ++u;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, units[u]);
  return text;
}

}  // namespace locosim
