// locosim — the strategy supervisor between the sensors and the slip controllers (docs/control.md).
// Owns: which strategy (control/control_strategy.h) the slip controllers run on, the switches
// between them, and what the controllers see in each:
//   starting  the wheel-based ground speed V̂ (control/wheel_based_speed_estimator.h) and the
//             slip signal of control/axle_slip_detector.h in place of the creep estimate;
//   creep     the radar's ground speed; the controllers estimate creep from it (6.3);
//   safety    as starting: V̂ and the slip signal, the radar ignored.
// The wheel-based estimate settles (no rise limit) over the first acceleration window.
// The achievable acceleration a_max = available tractive effort / train mass (the caller's),
// with the margin: a_lim = max((1 + margin)·a_max, 0.02 m/s²).
// Switches (v_up = starting speed, v_down = v_up − hysteresis; "agreeing": the radar's V_r
// within [V̂/(1 + 2·s_max) − ΔV, V̂ + ΔV], s_max the largest creep target, ΔV the disagreement
// threshold — under traction V̂ ≥ V and the slowest axle's creep is about its target or less):
//   starting → creep    V̂ ≥ v_up and the radar valid and agreeing;
//   starting → safety   V̂ ≥ v_up + hysteresis and the radar invalid for the drop-out time, or
//                       disagreeing for the disagreement time;
//   creep → starting    the ground speed (radar, or V̂ when invalid) below v_down, or the radar
//                       invalid for the drop-out time below v_up + hysteresis;
//   creep → safety      the radar invalid for the drop-out time above v_up + hysteresis
//                       (a drop-out), or disagreeing for the disagreement time (e.g. frozen);
//   safety → starting   V̂ below v_down;
//   safety → creep      the radar valid and agreeing for the hold time.
// The first sample picks creep if V̂ ≥ v_up and the radar is valid, else starting (no switch).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "control/axle_slip_detector.h"
#include "control/control_strategy.h"
#include "control/wheel_based_speed_estimator.h"

namespace locosim {

struct SupervisorSettings {
  bool enabled = false;
  double starting_speed_m_s = 5.0 / 3.6;        ///< v_up [m/s]
  double hysteresis_m_s = 1.0 / 3.6;            ///< v_up − v_down [m/s]
  double radar_disagreement_m_s = 3.0 / 3.6;    ///< ΔV [m/s]
  double disagreement_time_s = 0.5;             ///< disagreeing this long → safety [s]
  double dropout_time_s = 0.1;                  ///< invalid this long → safety (or starting) [s]
  double hold_s = 2.0;                          ///< valid and agreeing this long → back to creep [s]
  double acceleration_margin = 0.05;            ///< a_lim = (1 + margin)·a_max [-]
  double acceleration_threshold_m_s2 = 2.0;     ///< Δa over the slowest axle [m/s²]
  double acceleration_window_s = 0.2;           ///< W of the axle accelerations [s]
  /// The slip signal's denominator is max(V̂, this, the creep speed floor); 0: the floor alone [m/s]
  double slip_speed_floor_m_s = 0.0;
};

struct SupervisorInputs {
  double time_s = 0.0;
  double radar_speed_m_s = 0.0;   ///< the radar's reading (its last valid one if invalid) [m/s]
  bool radar_valid = true;
  std::array<double, AxleSlipDetector::kAxles> axle_speed_m_s{};  ///< measured ω × nominal r [m/s]
  /// a_max: (the motors' torques at the rail − the train's resistance) / train mass [m/s²]
  double achievable_acceleration_m_s2 = 0.0;
  double creep_target_max = 0.0;              ///< the largest creep target of the axles [-]
  double speed_floor_m_s = 0.5;               ///< creep guard near standstill [m/s]
};

struct SupervisorDecision {
  ControlStrategy strategy = ControlStrategy::Creep;
  double ground_speed_m_s = 0.0;   ///< what the controllers take as ground speed [m/s]
  bool use_slip_signal = false;    ///< the controllers regulate slip_signal instead of estimating creep
  std::array<double, AxleSlipDetector::kAxles> slip_signal{};
};

class TractionSupervisor {
 public:
  TractionSupervisor(const SupervisorSettings& settings, double sample_period_s);

  /// One control sample, in time order.
  const SupervisorDecision& update(const SupervisorInputs& in);

  ControlStrategy strategy() const { return decision_.strategy; }
  double wheelBasedSpeed_m_s() const { return estimator_.estimate_m_s(); }
  double accelerationLimit_m_s2() const { return acceleration_limit_m_s2_; }
  const std::vector<StrategySwitch>& switches() const { return switches_; }
  const SupervisorSettings& settings() const { return settings_; }

  /// The smallest acceleration limit, whatever the available effort [m/s²].
  static constexpr double kMinimumAccelerationLimit_m_s2 = 0.02;

 private:
  /// How long `condition` has held, updating its start time `since` (NaN: not holding) [s].
  static double holding(bool condition, double time_s, double& since);
  void switchTo(ControlStrategy to, double time_s, std::string reason);

  SupervisorSettings settings_;
  WheelBasedSpeedEstimator estimator_;
  AxleSlipDetector detector_;
  SupervisorDecision decision_;
  bool started_ = false;
  double acceleration_limit_m_s2_ = 0.0;
  double invalid_since_, disagree_since_, ok_since_;
  std::vector<StrategySwitch> switches_;
};

}  // namespace locosim
