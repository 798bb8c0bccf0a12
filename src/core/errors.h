// locosim — error types.
// Owns: the exception classes that reach the user. ConfigError is bad input (a file, a key,
// a value); SimulationError is a run that could not continue (NaN, runaway wheel spin) and
// names the time and the signal. Both carry a complete, user-readable message. oneLine()
// puts any message (Simbody's span several lines) on the one line the command prints.
#pragma once

#include <stdexcept>
#include <string>

namespace locosim {

/// Bad user input: the message names the file, the key, the bad value and what was expected.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that stopped: the message names the simulated time and the signal.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped on request (Ctrl-C); no result file is left behind.
class RunCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` on one line: line breaks and tabs become single spaces, trailing space removed.
inline std::string oneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    const char d = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    if (d == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += d;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace locosim
