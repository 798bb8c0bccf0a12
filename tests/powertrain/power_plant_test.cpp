// Tests of the power plant: notch line and power hyperbola (6.4)/(6.5), notch schedule,
// first-order lags (6.6)/(6.7), torque limiter and speed governor.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "powertrain/first_order_lag.h"
#include "powertrain/notch_schedule.h"
#include "powertrain/power_plant.h"
#include "powertrain/torque_source_drive.h"
#include "powertrain/tractive_effort.h"

namespace locosim {
namespace {

const TractiveEffortCurve kCurve{600000.0, 2900000.0, 10000.0};

TEST(TractiveEffort, FollowsTheNotchLineAtLowSpeed) {
  EXPECT_DOUBLE_EQ(kCurve.effort(8.0, 0.0), 600000.0);  // starting tractive effort
  EXPECT_DOUBLE_EQ(kCurve.effort(8.0, 2.0), 600000.0 - 20000.0);
  EXPECT_DOUBLE_EQ(kCurve.effort(4.0, 1.0), 300000.0 - 10000.0);
  EXPECT_FALSE(kCurve.powerLimited(8.0, 2.0));
}

TEST(TractiveEffort, FollowsThePowerHyperbolaAtHighSpeed) {
  for (double v : {8.0, 12.0, 19.44}) {
    EXPECT_NEAR(kCurve.effort(8.0, v) * v, 2900000.0, 1e-6);
    EXPECT_NEAR(kCurve.effort(4.0, v) * v, 2900000.0 * 16.0 / 64.0, 1e-6);
    EXPECT_TRUE(kCurve.powerLimited(8.0, v));
  }
  // SPEC §6: the power limit binds at 20 km/h with ≈ 522 kN (continuous rating 520 kN).
  EXPECT_NEAR(kCurve.effort(8.0, 20.0 / 3.6), 522000.0, 1000.0);
  EXPECT_TRUE(kCurve.powerLimited(8.0, 20.0 / 3.6));
}

TEST(TractiveEffort, IsContinuousAtTheBranchChangeAndNeverNegative) {
  // Notch 8: (600e3 − 1e4·v)·v = 2.9e6 at v = 5.26 m/s.
  const double v_switch = (60.0 - std::sqrt(60.0 * 60.0 - 4.0 * 290.0)) / 2.0;
  EXPECT_NEAR(kCurve.effort(8.0, v_switch - 1e-7), kCurve.effort(8.0, v_switch + 1e-7), 1.0);
  EXPECT_EQ(kCurve.effort(0.0, 0.0), 0.0);
  EXPECT_EQ(kCurve.effort(0.0, 10.0), 0.0);
  EXPECT_GE(kCurve.effort(1.0, 100.0), 0.0);
}

TEST(NotchSchedule, RampsLinearlyAndHolds) {
  const NotchSchedule schedule({{0.0, 0.0}, {2.0, 8.0}});
  EXPECT_DOUBLE_EQ(schedule.notchAt(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(schedule.notchAt(0.5), 2.0);
  EXPECT_DOUBLE_EQ(schedule.notchAt(2.0), 8.0);
  EXPECT_DOUBLE_EQ(schedule.notchAt(100.0), 8.0);
  EXPECT_THROW(NotchSchedule({{0.0, 9.0}}), std::invalid_argument);
  EXPECT_THROW(NotchSchedule({{1.0, 2.0}, {1.0, 3.0}}), std::invalid_argument);
}

TEST(FirstOrderLag, StepResponseMatchesTheExponential) {
  FirstOrderLag lag(0.8);
  lag.setStep(1e-3);
  for (int i = 0; i < 800; ++i) lag.advanceFixed(1.0);
  EXPECT_NEAR(lag.output(), 1.0 - std::exp(-1.0), 1e-12);
  FirstOrderLag instant(0.0);
  EXPECT_EQ(instant.advance(5.0, 1e-3), 5.0);
}

TEST(PowerPlant, SharesEffortAmongAxlesThroughTheLags) {
  PowerPlantParameters p;
  p.curve = kCurve;
  p.alternator_lag_s = 0.8;
  p.motor_lag_s = 0.033;
  p.motor_torque_limit_Nm = 53350.0;
  const double r = 0.5335;
  PowerPlant plant(p, 6, r, 1e-3);
  TorqueSourceDrive drive({{0}}, 1, p.motor_lag_s);
  const double effort = plant.demandedEffort(8.0, 0.0);
  const double speed = 0.0;
  for (int i = 0; i < 20000; ++i) {  // 20 s: both lags settled
    const double command = plant.limitTorque(plant.referenceTorque());
    plant.advance(effort);
    drive.advance(&command, &speed, 1e-3);
  }
  EXPECT_NEAR(plant.referenceTorque(), 600000.0 * r / 6.0, 1e-6);
  EXPECT_NEAR(drive.axleTorque_Nm(0), 53350.0, 1e-6);  // the limiter clips 53 350.0 N·m
  EXPECT_EQ(plant.limitTorque(-5.0), 0.0);
  EXPECT_EQ(plant.limitTorque(1e9), 53350.0);
}

TEST(PowerPlant, SpeedGovernorRemovesEffortAtTheLimit) {
  PowerPlantParameters p;
  p.curve = kCurve;
  p.motor_torque_limit_Nm = 1e5;
  p.speed_limit_m_s = 70.0 / 3.6;
  p.speed_limit_band_m_s = 1.0 / 3.6;
  PowerPlant plant(p, 6, 0.5335, 1e-3);
  EXPECT_DOUBLE_EQ(plant.demandedEffort(8.0, 60.0 / 3.6), kCurve.effort(8.0, 60.0 / 3.6));
  EXPECT_NEAR(plant.demandedEffort(8.0, 69.5 / 3.6), 0.5 * kCurve.effort(8.0, 69.5 / 3.6), 1e-6);
  EXPECT_EQ(plant.demandedEffort(8.0, 70.0 / 3.6), 0.0);
  EXPECT_EQ(plant.demandedEffort(8.0, 80.0 / 3.6), 0.0);
}

}  // namespace
}  // namespace locosim
