// locosim — DC generator drive (see dc_generator_drive.h).
#include "powertrain/dc_generator_drive.h"

#include <cmath>

namespace locosim {

double DcGeneratorDrive::voltageFor(double torque_Nm, const std::array<double, kMotors>& omega) const {
  if (!(torque_Nm > 0.0)) return 0.0;
  auto meanTorque = [&](double V) {
    double sum = 0.0;
    for (int m = 0; m < kMotors; ++m) sum += motor_.torque(motor_.current(V, omega[m]));
    return sum / kMotors;
  };
  if (meanTorque(p_.max_voltage_V) <= torque_Nm) return p_.max_voltage_V;
  double lo = 0.0, hi = p_.max_voltage_V;
  for (int iteration = 0; iteration < 50 && hi - lo > 1e-6; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (meanTorque(mid) < torque_Nm ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void DcGeneratorDrive::advance(double torque_command_Nm, const std::array<double, kMotors>& omega, double step_s) {
  const double target = voltageFor(torque_command_Nm, omega);
  const double decay = p_.excitation_lag_s > 0.0 ? std::exp(-step_s / p_.excitation_lag_s) : 0.0;
  voltage_ = target + (voltage_ - target) * decay;
  updateMotors(omega);
}

void DcGeneratorDrive::holdVoltage(double voltage_V, const std::array<double, kMotors>& omega) {
  voltage_ = voltage_V;
  updateMotors(omega);
}

void DcGeneratorDrive::updateMotors(const std::array<double, kMotors>& omega) {
  for (int m = 0; m < kMotors; ++m) {
    current_[m] = motor_.current(voltage_, omega[m]);
    torque_[m] = motor_.torque(current_[m]);
  }
}

}  // namespace locosim
