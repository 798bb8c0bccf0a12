// locosim — a series-wound DC traction motor, seen from the axle.
// Owns: the steady-state electrical characteristic of one motor whose field carries the
// armature current I (series winding), with a saturating magnetisation curve:
//   flux constant   k(I) = k_sat·I/(I + I_knee)          [N·m/A = V·s/rad, at the axle]
//   torque          T = k(I)·I                            [N·m at the axle, gear included]
//   terminal volts  V = k(I)·ω + R·I                      (back-EMF of its own speed + IR drop)
// Armature inductance is neglected (its ≈ 10 ms time constant is below the generator's).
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
  /// Current drawn at terminal voltage `voltage_V` while the axle turns at `omega_rad_s`
  /// (≥ 0; zero when the back-EMF alone exceeds the voltage). Newton on a monotone function.
  double current(double voltage_V, double omega_rad_s) const;
  const DcSeriesMotorParameters& parameters() const { return p_; }

 private:
  DcSeriesMotorParameters p_;
};

}  // namespace locosim
