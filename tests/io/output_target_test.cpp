// Tests of io/output_target: the checks on a target and the temporary file of each writer.
#include "io/output_target.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"

namespace locosim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("locosim_output_target_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(OutputFile, EachWriterHasItsOwnTemporaryFile) {
  const fs::path dir = scratch("own");
  const std::string target = (dir / "run.h5").string();
  OutputFile a(target), b(target);
  EXPECT_NE(a.temporaryPath(), b.temporaryPath());
  EXPECT_TRUE(fs::is_regular_file(a.temporaryPath()));
  EXPECT_EQ(a.temporaryPath().rfind(target + ".", 0), 0u);
  EXPECT_EQ(a.temporaryPath().substr(a.temporaryPath().size() - 8), ".partial");
}

TEST(OutputFile, CommitReplacesAnEarlierFileAndDiscardKeepsIt) {
  const fs::path dir = scratch("commit");
  const fs::path target = dir / "run.csv";
  std::ofstream(target) << "earlier\n";
  std::string temporary;
  {
    OutputFile failed(target.string());
    temporary = failed.temporaryPath();
    std::ofstream(temporary) << "half";
  }  // not committed
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(contents(target), "earlier\n");
  OutputFile done(target.string());
  std::ofstream(done.temporaryPath()) << "new\n";
  done.commit();
  EXPECT_EQ(contents(target), "new\n");
  EXPECT_FALSE(fs::exists(done.temporaryPath()));
}

TEST(OutputFile, ACreationErrorNamesTheFile) {
  try {
    OutputFile file("/nonexistent_locosim_dir/run.h5");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "writing /nonexistent_locosim_dir/run.h5: No such file or directory");
  }
}

TEST(CheckOutputTarget, RefusesNonRegularFilesInputsAndEmptyPaths) {
  const fs::path dir = scratch("check");
  const fs::path config = dir / "x.yaml";
  std::ofstream(config) << "model: single_wheelset\n";
  fs::create_directory(dir / "sub");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  fs::create_symlink(config, dir / "link.h5");
  const std::vector<InputFile> inputs = {{"config file", config.string()}};
  EXPECT_THROW(checkOutputTarget("", inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget((dir / "sub").string(), inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget((dir / "fifo").string(), inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget("/dev/null", inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget((dir / "sub" / ".." / "x.yaml").string(), inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget((dir / "link.h5").string(), inputs), ConfigError);
  EXPECT_THROW(checkOutputTarget((dir / "missing" / "run.h5").string(), inputs), ConfigError);
  EXPECT_NO_THROW(checkOutputTarget((dir / "run.h5").string(), inputs));
  EXPECT_NO_THROW(checkOutputTarget((dir / "made" / "run.h5").string(), inputs, MissingDirectory::Create));
  EXPECT_TRUE(fs::is_directory(dir / "made"));
  try {
    checkOutputTarget((dir / "sub" / ".." / "x.yaml").string(), inputs);
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is the run's config file " + config.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace locosim
