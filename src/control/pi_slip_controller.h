// locosim — PI slip controller acting on excess slip only (SPEC §5, 6.22–6.25).
// Owns: one controller's state (the integral) and its sampled update.
//   e   = s_opt − s_est                           (6.22)
//   e_c = min(e, 0)  — only slip above the target  (6.23, 6.24)
//   ΔT  = K_P·e_c + K_I·I,  ΔT ≤ 0                  (6.25)
// Anti-windup (locosim's choice, documented in docs/control.md):
//   * the integral I integrates the full error e, but is clamped to I ≤ 0. While slip is
//     above target it accumulates a torque reduction; once slip falls below target the
//     positive error unwinds it back to zero, so the reduction is released (the torque
//     recovers after a wet window) but the controller never adds torque above T_ref;
//   * the integral stops growing more negative once the reduction already cancels the
//     whole reference torque (K_I·I ≤ −T_ref), so it cannot wind up below zero torque.
// "Active" means ΔT < 0, i.e. the controller is actually reducing torque.
#pragma once

namespace locosim {

struct PiGains {
  double kp_Nm = 0.0;          ///< K_P [N·m per unit creep]
  double ki_Nm_per_s = 0.0;    ///< K_I [N·m per (unit creep·s)]
};

class PiSlipController {
 public:
  PiSlipController() = default;
  PiSlipController(const PiGains& gains, double sample_period_s)
      : gains_(gains), sample_period_s_(sample_period_s) {}

  /// One sample: returns ΔT ≤ 0 [N·m] to add to `reference_torque_Nm`.
  double update(double creep_target, double creep_estimate, double reference_torque_Nm);

  double integral() const { return integral_; }
  bool active() const { return active_; }
  void reset() { integral_ = 0.0; active_ = false; }

 private:
  PiGains gains_;
  double sample_period_s_ = 0.0;
  double integral_ = 0.0;   ///< ∫ e dt, clamped ≤ 0 [unit creep · s]
  bool active_ = false;
};

}  // namespace locosim
