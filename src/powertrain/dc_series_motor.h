// locosim — a series-wound DC traction motor, seen from the axle.
// Owns: the steady-state electrical characteristic of one motor whose field carries the
// armature current I (series winding), with a saturating magnetisation curve:
//   flux constant   k(I) = k_sat·I/(I + I_knee)          [N·m/A = V·s/rad, at the axle]
//   torque          T = k(I)·I                            [N·m at the axle, gear included]
//   terminal volts  V = k(I)·ω + R·I                      (back-EMF of its own speed + IR drop)
// and of two such motors in series (one current I through both):
//   V = k(I)·(ω_a + ω_b) + 2·R·I.
// A negative axle speed counts as zero (no regeneration). Armature inductance is neglected
// (its ≈ 10 ms time constant is below the generator's).
#pragma once

namespace locosim {

struct DcSeriesMotorParameters {
  double saturated_flux_constant_Nm_per_A = 0.0;  ///< k_sat [N·m/A] at the axle
  double knee_current_A = 0.0;                    ///< I_knee of the magnetisation curve [A]
  double resistance_ohm = 0.0;                    ///< armature + field resistance R [Ω]
};

class DcSeriesMotor {
 public:
  DcSeriesMotor() = default;
  explicit DcSeriesMotor(const DcSeriesMotorParameters& p) : p_(p) {}

  double fluxConstant(double current_A) const {
    return current_A > 0.0 ? p_.saturated_flux_constant_Nm_per_A * current_A / (current_A + p_.knee_current_A) : 0.0;
  }
  double torque(double current_A) const { return fluxConstant(current_A) * current_A; }
  /// The current at which the motor gives `torque_Nm` (the inverse of torque(), which rises
  /// monotonically with I ≥ 0): the positive root of k_sat·I² − T·I − T·I_knee = 0; 0 for
  /// T ≤ 0, +∞ for T = +∞.
  double currentForTorque(double torque_Nm) const;
  /// Terminal voltage at `current_A` while the axle turns at `omega_rad_s`: k(I)·ω + R·I.
  double terminalVoltage(double current_A, double omega_rad_s) const;
  /// Current drawn at terminal voltage `voltage_V` while the axle turns at `omega_rad_s`
  /// (≥ 0; zero when the back-EMF alone exceeds the voltage).
  double current(double voltage_V, double omega_rad_s) const { return solveCurrent(voltage_V, clampSpeed(omega_rad_s), 1); }
  /// Current through two of these motors in series across `voltage_V`, their axles turning at
  /// `omega_a_rad_s` and `omega_b_rad_s`: solves k(I)·(ω_a + ω_b) + 2·R·I = V (≥ 0).
  double pairCurrent(double voltage_V, double omega_a_rad_s, double omega_b_rad_s) const {
    return solveCurrent(voltage_V, clampSpeed(omega_a_rad_s) + clampSpeed(omega_b_rad_s), 2);
  }
  const DcSeriesMotorParameters& parameters() const { return p_; }

 private:
  static double clampSpeed(double omega_rad_s) { return omega_rad_s > 0.0 ? omega_rad_s : 0.0; }
  /// Solves k(I)·Ω + n·R·I = V for I ≥ 0 (Ω ≥ 0 the sum of the n motors' speeds): the
  /// positive root of the quadratic this is once multiplied by I + I_knee.
  double solveCurrent(double voltage_V, double omega_sum_rad_s, int motors_in_series) const;
  DcSeriesMotorParameters p_;
};

}  // namespace locosim
