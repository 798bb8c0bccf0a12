// Tests of the strategy supervisor with synthetic sensor signals: every switch against the
// documented thresholds computed here from the signal itself (a ramp reaches v at t = v/a), the
// starting strategy's torque reduction of an axle accelerating beyond the achievable
// acceleration, and the wheel-based speed estimate against the true speed, bounded by the
// slowest axle's creep.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "control/traction_controller.h"
#include "control/traction_supervisor.h"

namespace locosim {
namespace {

constexpr double kT = 1e-3;  // control period [s]

std::array<double, 6> allAxles(double v) {
  std::array<double, 6> out{};
  out.fill(v);
  return out;
}

SupervisorInputs inputs(double t, double radar, bool valid, const std::array<double, 6>& axles, double a_max = 0.25) {
  SupervisorInputs in;
  in.time_s = t;
  in.radar_speed_m_s = radar;
  in.radar_valid = valid;
  in.axle_speed_m_s = axles;
  in.achievable_acceleration_m_s2 = a_max;
  in.creep_target_max = 0.1;
  return in;
}

/// What the axle controllers see behind the supervisor's decision: its ground speed and slip
/// signal, a reference torque of 50 kN·m and a creep target of 0.1 on every axle.
ControlInputs controllerInputs(const SupervisorDecision& d, const std::array<double, 6>& wheel_speed_m_s) {
  ControlInputs in;
  in.ground_speed_m_s = d.ground_speed_m_s;
  in.use_slip_signal = d.use_slip_signal;
  in.slip_signal = d.slip_signal;
  in.reference_torque_Nm = 50000.0;
  in.creep_target.fill(0.1);
  for (int a = 0; a < 6; ++a) in.wheel_speed_m_s[a] = wheel_speed_m_s[a];
  return in;
}

TEST(TractionSupervisor, StartsInStartingAndSwitchesToCreepAtTheStartingSpeedWithHysteresis) {
  SupervisorSettings settings;  // 5 km/h, hysteresis 1 km/h
  TractionSupervisor s(settings, kT);
  const double a = 0.2;  // ramp up to 8 km/h, then down at the same rate
  const double v_top = 8.0 / 3.6, t_top = v_top / a;
  for (long long k = 0; k * kT <= 2.0 * t_top; ++k) {
    const double t = k * kT;
    const double V = t <= t_top ? a * t : v_top - a * (t - t_top);
    const bool radar_valid = V >= 5.0 / 3.6;  // a radar valid from 5 km/h on
    s.update(inputs(t, V, radar_valid, allAxles(V)));
    if (k == 0) {
      EXPECT_EQ(s.strategy(), ControlStrategy::Starting);
    }
  }
  ASSERT_EQ(s.switches().size(), 2u);
  const double t_up = (5.0 / 3.6) / a;
  EXPECT_EQ(s.switches()[0].to, ControlStrategy::Creep);
  EXPECT_NEAR(s.switches()[0].time_s, t_up, 2 * kT);
  // Down: not at 5 km/h but at 4 km/h (the radar, invalid below 5 km/h, is only just past the
  // drop-out time there: the switch is below 5 km/h, at 4 km/h or at 5 km/h less 0.1 s).
  const double t_down_4 = t_top + (v_top - 4.0 / 3.6) / a;
  const double t_invalid = t_top + (v_top - 5.0 / 3.6) / a;
  EXPECT_EQ(s.switches()[1].to, ControlStrategy::Starting);
  EXPECT_GT(s.switches()[1].time_s, t_invalid);
  EXPECT_LE(s.switches()[1].time_s, std::min(t_down_4, t_invalid + settings.dropout_time_s) + 2 * kT);
  std::printf("[supervisor] up at %.3f s (5 km/h at %.3f s), down at %.3f s: %s\n", s.switches()[0].time_s, t_up,
              s.switches()[1].time_s, s.switches()[1].reason.c_str());
}

TEST(TractionSupervisor, HysteresisKeepsCreepModeBetweenTheThresholdsWithAValidRadar) {
  TractionSupervisor s(SupervisorSettings{}, kT);
  // Up to 6 km/h at 0.5 m/s² (within a_lim = 1.05·0.6 m/s²), then down to 4.2 km/h and hold: the
  // radar valid throughout.
  double t = 0.0;
  for (; t < 6.0 / 3.6 / 0.5; t += kT) s.update(inputs(t, 0.5 * t, true, allAxles(0.5 * t), 0.6));
  ASSERT_EQ(s.strategy(), ControlStrategy::Creep);
  for (double V = 6.0 / 3.6; V > 4.2 / 3.6; V -= 0.5 * kT, t += kT) s.update(inputs(t, V, true, allAxles(V)));
  for (int k = 0; k < 1000; ++k, t += kT) s.update(inputs(t, 4.2 / 3.6, true, allAxles(4.2 / 3.6)));
  EXPECT_EQ(s.strategy(), ControlStrategy::Creep);  // 4.2 km/h is inside the band 4…5 km/h
  for (int k = 0; k < 10; ++k, t += kT) s.update(inputs(t, 3.9 / 3.6, true, allAxles(3.9 / 3.6)));
  EXPECT_EQ(s.strategy(), ControlStrategy::Starting);
}

TEST(TractionSupervisor, RadarDropOutSwitchesToSafetyAfterTheDropOutTimeAndBackAfterTheHold) {
  SupervisorSettings settings;
  TractionSupervisor s(settings, kT);
  const double V = 10.0, t_fail = 1.0, t_back = 3.0;
  for (long long k = 0; k * kT <= 6.0; ++k) {
    const double t = k * kT;
    const bool valid = t < t_fail || t >= t_back;
    s.update(inputs(t, valid ? V : 9.0, valid, allAxles(V * 1.05)));
  }
  ASSERT_EQ(s.switches().size(), 2u) << s.switches()[0].reason;
  EXPECT_EQ(s.switches()[0].from, ControlStrategy::Creep);
  EXPECT_EQ(s.switches()[0].to, ControlStrategy::Safety);
  EXPECT_NEAR(s.switches()[0].time_s, t_fail + settings.dropout_time_s, 2 * kT);
  EXPECT_EQ(s.switches()[1].to, ControlStrategy::Creep);
  EXPECT_NEAR(s.switches()[1].time_s, t_back + settings.hold_s, 2 * kT);
}

TEST(TractionSupervisor, FrozenRadarSwitchesToSafetyWhenItDisagreesForTheDisagreementTime) {
  SupervisorSettings settings;
  TractionSupervisor s(settings, kT);
  const double a = 0.5, V0 = 10.0, t_freeze = 1.0, creep = 0.05;
  for (long long k = 0; k * kT <= 10.0; ++k) {
    const double t = k * kT;
    const double V = V0 + a * t;
    const double radar = t < t_freeze ? V : V0 + a * t_freeze;  // stuck, still "valid"
    s.update(inputs(t, radar, true, allAxles(V * (1.0 + creep)), 0.6));
  }
  ASSERT_FALSE(s.switches().empty());
  EXPECT_EQ(s.switches()[0].to, ControlStrategy::Safety);
  // The radar leaves the band [V̂/(1 + 2·0.1) − 3 km/h, …] at V̂ = 1.2·(V_frozen + 3 km/h).
  const double V_frozen = V0 + a * t_freeze;
  const double V_leaves = 1.2 * (V_frozen + 3.0 / 3.6) / (1.0 + creep);
  const double t_expected = (V_leaves - V0) / a + settings.disagreement_time_s;
  EXPECT_NEAR(s.switches()[0].time_s, t_expected, 3 * kT);
  std::printf("[supervisor] frozen at %.1f s: safety at %.3f s (expected %.3f s): %s\n", t_freeze, s.switches()[0].time_s,
              t_expected, s.switches()[0].reason.c_str());
}

TEST(TractionSupervisor, RadarInvalidBelowTheStartingSpeedIsNotAFailure) {
  TractionSupervisor s(SupervisorSettings{}, kT);
  for (long long k = 0; k * kT <= 5.0; ++k) s.update(inputs(k * kT, 0.0, false, allAxles(0.3 * k * kT)));
  // 0 → 1.5 m/s = 5.4 km/h with the radar invalid throughout: starting, never safety below
  // 6 km/h (starting speed + hysteresis).
  EXPECT_EQ(s.strategy(), ControlStrategy::Starting);
  EXPECT_TRUE(s.switches().empty());
}

/// The first time (from `t_slip`) the axle controller of axle 5 reduces torque when axle 5 slips
/// at 6 m/s² from `t_slip` at ground speed V0 (radar invalid: the supervisor's slip signal);
/// also checks that no other axle is reduced.
double firstReductionOfASlippingAxle(const SupervisorSettings& settings, double V0, double t_slip, bool& others_untouched) {
  TractionSupervisor s(settings, kT);
  const auto control = makeTractionController("axle", PiGains{3.0e6, 0.0}, kT, ReferenceAxleDetector());
  ControlOutputs out;
  out.reference_axle.assign(6, 0);
  others_untouched = true;
  for (long long k = 0; k * kT <= t_slip + 0.5; ++k) {
    const double t = k * kT;
    std::array<double, 6> v = allAxles(V0 + 0.1 * t);
    if (t >= t_slip) v[4] += 6.0 * (t - t_slip);
    const SupervisorDecision& d = s.update(inputs(t, 0.0, false, v, 0.15));
    EXPECT_NE(d.strategy, ControlStrategy::Creep);
    control->update(controllerInputs(d, v), out);
    for (int a : {0, 1, 2, 3, 5})
      if (out.reduction_Nm[a] != 0.0) others_untouched = false;
    if (out.reduction_Nm[4] < 0.0) return t;
  }
  return std::nan("");
}

TEST(TractionSupervisor, StartingStrategyReducesTheTorqueOfAnAxleAcceleratingBeyondTheAchievableAcceleration) {
  // From standstill: five axles follow a train accelerating at 0.1 m/s²; axle 3 runs away at
  // 1 m/s², beyond a_lim = 1.05·0.15 m/s² (below the acceleration term's threshold, so it is the
  // speed term that catches it).
  TractionSupervisor s(SupervisorSettings{}, kT);
  const auto control = makeTractionController("axle", PiGains{3.0e6, 0.0}, kT, ReferenceAxleDetector());
  ControlOutputs out;
  out.reference_axle.assign(6, 0);
  double first_reduction = std::nan("");
  bool others_untouched = true;
  for (long long k = 0; k * kT <= 1.0; ++k) {
    const double t = k * kT;
    std::array<double, 6> v = allAxles(0.1 * t);
    v[2] = 1.0 * t;
    const SupervisorDecision& d = s.update(inputs(t, 0.0, false, v, 0.15));
    ASSERT_EQ(d.strategy, ControlStrategy::Starting);
    control->update(controllerInputs(d, v), out);
    if (std::isnan(first_reduction) && out.reduction_Nm[2] < 0.0) first_reduction = t;
    for (int a : {0, 1, 3, 4, 5})
      if (out.reduction_Nm[a] != 0.0) others_untouched = false;
  }
  EXPECT_TRUE(others_untouched);
  // The ground estimate follows the slowest axles (0.1 m/s² < a_lim): axle 3's signal is
  // (1 − 0.1)·t / 0.5 m/s (the speed floor), past the 0.1 target at t = 0.0556 s.
  EXPECT_NEAR(first_reduction, 0.05 / 0.9, 2 * kT);
  EXPECT_LT(out.reduction_Nm[2], -50000.0);  // the whole torque is off by the end
}

TEST(TractionSupervisor, AccelerationTermCatchesAFastSlipEarlier) {
  // At 10 m/s with the radar invalid (starting, then safety): axle 5 slips at 6 m/s² from 1 s
  // while the others and the estimate V̂ = 10 + 0.1·t m/s follow the train. Speed term alone:
  // 6δ/V̂ = 0.1. With the acceleration term over W = 0.2 s (δ < W: a_5 − a_slowest = 6δ/W),
  // threshold 2 m/s²: 6δ/V̂ + (6δ/W − 2)·W/V̂ = 0.1.
  SupervisorSettings with_term;
  SupervisorSettings without_term;
  without_term.acceleration_threshold_m_s2 = 100.0;
  bool untouched_with = false, untouched_without = false;
  const double t_with = firstReductionOfASlippingAxle(with_term, 10.0, 1.0, untouched_with);
  const double t_without = firstReductionOfASlippingAxle(without_term, 10.0, 1.0, untouched_without);
  EXPECT_TRUE(untouched_with);
  EXPECT_TRUE(untouched_without);
  const double delta_without = 0.1 * (10.0 + 0.1) / (6.0 - 0.01);  // V̂ = 10 + 0.1·(1 + δ)
  const double delta_with = (0.1 * (10.0 + 0.1) + 2.0 * 0.2) / (12.0 - 0.01);
  EXPECT_NEAR(t_without - 1.0, delta_without, 1.5 * kT);
  EXPECT_NEAR(t_with - 1.0, delta_with, 1.5 * kT);
  std::printf("[supervisor] 6 m/s^2 slip at 10 m/s: torque reduced after %.3f s (speed term only: %.3f s)\n",
              t_with - 1.0, t_without - 1.0);
}

TEST(TractionSupervisor, WheelBasedEstimateLiesBetweenTheTrueSpeedAndTheSlowestAxle) {
  // Traction at 0.3 m/s² from 8 m/s; creeps of the axles random in 0.02…0.12, and from 2 s to 3 s
  // all six slip together at a creep growing by 0.5 per second: the estimate must not follow.
  WheelBasedSpeedEstimator estimator(kT);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> creep(0.02, 0.12);
  const double a = 0.3, a_lim = 1.2 * 0.3;
  double worst_above = 0.0, worst_below = 0.0, max_creep_of_estimate = 0.0;
  for (long long k = 0; k * kT <= 5.0; ++k) {
    const double t = k * kT;
    const double V = 8.0 + a * t;
    std::array<double, 6> v{};
    double slowest_creep = 1.0;
    for (double& x : v) {
      double s = creep(random);
      if (t >= 2.0 && t < 3.0) s += 0.5 * (t - 2.0);
      slowest_creep = std::min(slowest_creep, s);
      x = V * (1.0 + s);
    }
    const double estimate = estimator.update(v, a_lim);
    worst_below = std::max(worst_below, V - estimate);
    worst_above = std::max(worst_above, estimate - V * (1.0 + slowest_creep));
    max_creep_of_estimate = std::max(max_creep_of_estimate, estimate / V - 1.0);
  }
  EXPECT_LE(worst_below, 1e-12);  // never below the true speed
  EXPECT_LE(worst_above, 1e-12);  // never above the slowest axle
  // While all six slip the estimate rises by a_lim at most: the creep it reaches stays below
  // 0.12 (its start) + (a_lim − a)·1 s / V.
  EXPECT_LT(max_creep_of_estimate, 0.12 + (a_lim - a) * 1.0 / 8.0 + 1e-9);
  std::printf("[supervisor] wheel-based estimate: at most %.4f above the true speed (creep)\n", max_creep_of_estimate);
}

}  // namespace
}  // namespace locosim
