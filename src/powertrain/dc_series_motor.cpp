// locosim — series-wound DC motor characteristic (see dc_series_motor.h).
#include "powertrain/dc_series_motor.h"

#include <cmath>
#include <limits>

namespace locosim {

double DcSeriesMotor::currentForTorque(double torque_Nm) const {
  if (!(torque_Nm > 0.0)) return 0.0;
  if (std::isinf(torque_Nm)) return std::numeric_limits<double>::infinity();
  const double T = torque_Nm, ks = p_.saturated_flux_constant_Nm_per_A, Ik = p_.knee_current_A;
  return (T + std::sqrt(T * T + 4.0 * ks * Ik * T)) / (2.0 * ks);
}

double DcSeriesMotor::terminalVoltage(double current_A, double omega_rad_s) const {
  return fluxConstant(current_A) * clampSpeed(omega_rad_s) + p_.resistance_ohm * current_A;
}

double DcSeriesMotor::solveCurrent(double voltage_V, double omega, int n) const {
  if (!(voltage_V > 0.0)) return 0.0;
  const double R = n * p_.resistance_ohm, ks = p_.saturated_flux_constant_Nm_per_A, Ik = p_.knee_current_A;
  // k(I)·Ω + R·I = V with k(I) = k_sat·I/(I + I_knee), times (I + I_knee):
  //   R·I² + b·I − V·I_knee = 0,  b = k_sat·Ω + R·I_knee − V,
  // whose one positive root (the product of the roots, −V·I_knee/R, is negative) is taken in the
  // form that does not cancel: 2·V·I_knee/(b + √D) for b > 0, (√D − b)/(2R) otherwise.
  const double b = ks * omega + R * Ik - voltage_V;
  const double root = std::sqrt(b * b + 4.0 * R * voltage_V * Ik);
  return b > 0.0 ? 2.0 * voltage_V * Ik / (b + root) : (root - b) / (2.0 * R);
}

}  // namespace locosim
