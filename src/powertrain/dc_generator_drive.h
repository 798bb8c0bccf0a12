// locosim — DC drive: series motors in parallel on one traction generator (SPEC Fig 6.5a).
// Owns: the common generator voltage and the torque of each motor that follows from it.
// The locomotive's controller acts on the generator, not on the motors: its torque command
// (the mean per-axle torque wanted, after slip control and the limiter) sets, through the
// excitation regulator, the voltage at which the six motors at their present speeds would
// give that mean torque; the generator voltage follows with the excitation lag τ_g and is
// capped at V_max. Each motor then draws the current its own back-EMF allows, so an axle
// that starts to slip loses torque by itself.
#pragma once

#include <array>

#include "powertrain/dc_series_motor.h"

namespace locosim {

struct DcGeneratorDriveParameters {
  DcSeriesMotorParameters motor;
  double max_voltage_V = 0.0;     ///< generator voltage limit [V]
  double excitation_lag_s = 0.0;  ///< τ_g [s]
};

class DcGeneratorDrive {
 public:
  static constexpr int kMotors = 6;

  DcGeneratorDrive() = default;
  explicit DcGeneratorDrive(const DcGeneratorDriveParameters& p) : p_(p), motor_(p.motor) {}

  /// The voltage at which the motors at `omega` give the mean torque `torque_Nm` (bisection;
  /// capped at V_max).
  double voltageFor(double torque_Nm, const std::array<double, kMotors>& omega_rad_s) const;
  /// One step of `step_s`: the excitation regulator aims at voltageFor(command) and the
  /// generator voltage follows with its lag; then every motor's current and torque.
  void advance(double torque_command_Nm, const std::array<double, kMotors>& omega_rad_s, double step_s);
  /// Sets the generator voltage directly (tests) and updates the motors.
  void holdVoltage(double voltage_V, const std::array<double, kMotors>& omega_rad_s);

  double voltage_V() const { return voltage_; }
  double current_A(int motor) const { return current_[motor]; }
  double torque_Nm(int motor) const { return torque_[motor]; }
  const DcSeriesMotor& motor() const { return motor_; }

 private:
  void updateMotors(const std::array<double, kMotors>& omega_rad_s);
  DcGeneratorDriveParameters p_;
  DcSeriesMotor motor_;
  double voltage_ = 0.0;
  std::array<double, kMotors> current_{}, torque_{};
};

}  // namespace locosim
