// locosim — the low-speed guard of the explicit integration.
// Owns: how many equal sub-steps a fixed step h needs so that Heun's method resolves the
// creep dynamics: at small creep their eigenvalue λ (r²·k/(J·V) for a wheelset on a fixed
// ground speed) grows without bound as V → 0, and explicit Heun needs h·λ < 2. Steps with
// h·λ above kMaxStepTimesRate are split; more than kMaxSubsteps is refused, naming the time,
// the rate and the step (a wrong inertia or step, not a physical state).
// Also: the number format used in run-time error messages.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.h"

namespace locosim {

/// A number for a message, six significant digits: "1.234", "1e-05".
inline std::string messageNumber(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

/// Heun's amplification at h·λ = 1.5 is 0.63 (monotone decay).
constexpr double kMaxStepTimesRate = 1.5;
constexpr int kMaxSubsteps = 100;

/// Sub-steps for step `step_s` with creep-dynamics rate `rate_per_s` at time `t`;
/// `describe()` names the dynamics for the message (called only on the error path, so
/// the hot loop builds no strings), e.g. "axle 1 creep dynamics at 0.5 m/s".
template <class Describe>
int creepSubsteps(double step_s, double rate_per_s, double t, Describe&& describe) {
  const double needed = std::ceil(step_s * rate_per_s / kMaxStepTimesRate);
  if (!(needed <= kMaxSubsteps))
    throw SimulationError("contact too stiff for the step at t = " + messageNumber(t) + " s: " + describe() + " (" +
                          messageNumber(rate_per_s) + " 1/s) would need " + messageNumber(needed) +
                          " sub-steps of simulation.step_s = " + messageNumber(step_s) +
                          " s; reduce step_s, raise creep_speed_floor_m_s, or check the wheelset inertia");
  return needed < 1.0 ? 1 : static_cast<int>(needed);
}

}  // namespace locosim
