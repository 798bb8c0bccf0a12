// locosim — shared helpers of the fuzz targets (tests/fuzz, docs/testing.md).
// Each target is an LLVMFuzzerTestOneInput(data, size): built with libFuzzer by
// scripts/fuzz.sh, and with replay_main.cpp (no libFuzzer) for the ctest replay of the
// regression inputs. A ConfigError is the expected answer to bad input; any other
// exception escaping, a crash or a sanitizer report is a finding.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "core/errors.h"

namespace locosim::fuzz {

/// A directory of this process's own, removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "locosim-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      std::perror("locosim fuzz: mkdtemp");
      std::abort();
    }
    static const std::string keep = pattern;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(keep, ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) {
    std::fprintf(stderr, "locosim fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "locosim fuzz: cannot read %s\n", path.c_str());
    std::abort();
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs `body`; a ConfigError is fine, anything else escaping aborts with its message.
template <class Body>
int expectOnlyConfigErrors(Body&& body) {
  try {
    body();
  } catch (const locosim::ConfigError&) {
    // the expected answer to bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "locosim fuzz: unexpected exception (not a ConfigError): %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "locosim fuzz: unexpected non-std exception\n");
    std::abort();
  }
  return 0;
}

}  // namespace locosim::fuzz
