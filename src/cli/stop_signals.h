// locosim — the signals that stop a run or a comparison: SIGINT, SIGTERM and SIGHUP.
// Owns: one process-wide stop flag (what RunMonitor::cancel points at), the handler that sets
// it and remembers which signal came, and the exit code and name reported for it
// (128 + signal: 130, 143, 129).
#pragma once

#include <atomic>
#include <csignal>
#include <string>

namespace locosim {

namespace stop_signals_detail {
inline std::atomic<bool> stop{false};
inline std::atomic<int> signal{0};
extern "C" inline void onStopSignal(int number) {
  signal.store(number);
  stop.store(true);
}
}  // namespace stop_signals_detail

/// Installs the handler for SIGINT, SIGTERM and SIGHUP; returns the flag it sets.
inline const std::atomic<bool>& installStopSignals() {
  std::signal(SIGINT, stop_signals_detail::onStopSignal);
  std::signal(SIGTERM, stop_signals_detail::onStopSignal);
  std::signal(SIGHUP, stop_signals_detail::onStopSignal);
  return stop_signals_detail::stop;
}

inline bool stopRequested() { return stop_signals_detail::stop.load(); }

/// The signal that asked to stop (SIGINT if none was recorded).
inline int stopSignal() {
  const int number = stop_signals_detail::signal.load();
  return number > 0 ? number : SIGINT;
}

/// The exit code for a stop by signal: 128 + signal.
inline int stopExitCode() { return 128 + stopSignal(); }

inline std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace locosim
