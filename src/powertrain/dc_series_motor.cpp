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
  // f(I) = k(I)·Ω + n·R·I − V is increasing in I ≥ 0 with f(0) = −V < 0: bracket and Newton.
  double lo = 0.0, hi = voltage_V / R;
  double I = hi;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double k = ks * I / (I + Ik);
    const double f = k * omega + R * I - voltage_V;
    if (std::fabs(f) < 1e-9 * voltage_V) break;
    if (f > 0.0) hi = I; else lo = I;
    const double dk = ks * Ik / ((I + Ik) * (I + Ik));
    double next = I - f / (dk * omega + R);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    I = next;
  }
  return I;
}

}  // namespace locosim
