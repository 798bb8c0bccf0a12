// locosim — the output size limit and signal names shared by the commands that write results.
#pragma once

#include <csignal>
#include <string>

#include "core/scenario.h"

namespace locosim {

/// Default of --max-output-gb (run, compare) [GB, 10^9 bytes].
constexpr double kDefaultMaxOutputGb = 20.0;

/// Rows a scenario's result file will hold: one per step and the initial row.
inline long long resultRows(const Scenario& scenario) {
  return static_cast<long long>(scenario.simulation.duration_s / scenario.simulation.step_s + 0.5) + 1;
}

inline std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace locosim
