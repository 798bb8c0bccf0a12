// locosim — diesel-electric power plant of the locomotive (SPEC §3).
// Owns the chain from driver's notch to the reference torque of each motorised wheelset:
//   notch, speed → tractive effort F_t (6.4/6.5), optionally capped by a speed governor
//   → per-axle torque demand F_t·r/n_m → diesel–alternator lag τ1 (6.6) → reference T_ref
//   (the traction controller adds its ΔT ≤ 0 here) → torque limiter [0, T_max].
// The drive (powertrain/traction_drive.h) turns the limited command into axle torque.
// Torques are at the axle (wheel side of the gearbox) [N·m].
#pragma once

#include <limits>

#include "powertrain/first_order_lag.h"
#include "powertrain/tractive_effort.h"

namespace locosim {

struct PowerPlantParameters {
  TractiveEffortCurve curve;
  double alternator_lag_s = 0.8;         ///< τ1 [s]
  double motor_lag_s = 0.033;            ///< τ2 of the drive's torque response (6.7) [s]
  double motor_torque_limit_Nm = 0.0;    ///< torque limiter, per axle [N·m]
  /// Speed governor: the effort falls linearly to zero over `speed_limit_band_m_s` below
  /// `speed_limit_m_s`, so the train settles just under the limit. Infinite = no governor.
  double speed_limit_m_s = std::numeric_limits<double>::infinity();
  double speed_limit_band_m_s = 1.0 / 3.6;
};

class PowerPlant {
 public:
  /// `motorised_axles` n_m share the effort.
  PowerPlant(const PowerPlantParameters& parameters, int motorised_axles, double wheel_radius_m, double step_s);

  /// Tractive effort the power plant asks for at the rail [N] (curve × governor).
  double demandedEffort(double notch, double speed_m_s) const;
  /// Torque limiter applied to a commanded torque [N·m].
  double limitTorque(double torque_Nm) const;

  /// Advances one fixed step: the alternator lag towards `effort_N`·r/n_m.
  void advance(double effort_N);

  /// Output of the diesel–alternator lag: reference torque per axle before control [N·m].
  double referenceTorque() const { return alternator_.output(); }
  const PowerPlantParameters& parameters() const { return parameters_; }

 private:
  PowerPlantParameters parameters_;
  double wheel_radius_m_;
  int motorised_axles_;
  FirstOrderLag alternator_;
};

}  // namespace locosim
