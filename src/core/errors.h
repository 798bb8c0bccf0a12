// locosim — error types.
// Owns: the exception classes that reach the user. ConfigError is bad input (a file, a key,
// a value); SimulationError is a run that could not continue (NaN, runaway wheel spin) and
// names the time and the signal. Both carry a complete, user-readable message.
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

}  // namespace locosim
