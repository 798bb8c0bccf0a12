// Tests of the series-wound DC motor and the generator drive: the characteristic, the
// reference locomotive's starting effort and power, and the self-correction of a slipping
// axle on a common generator voltage.
#include <gtest/gtest.h>

#include <cmath>

#include "powertrain/dc_generator_drive.h"
#include "powertrain/dc_series_motor.h"

namespace locosim {
namespace {

// The defaults of configs using dc_series_parallel (docs/control.md gives their derivation).
DcGeneratorDriveParameters referenceDrive() {
  DcGeneratorDriveParameters p;
  p.motor = {53.6, 400.0, 0.05};
  p.max_voltage_V = 1300.0;
  p.excitation_lag_s = 0.3;
  return p;
}
constexpr double kRadius = 0.5335;

TEST(DcSeriesMotor, CurrentSatisfiesTheVoltageEquation) {
  const DcSeriesMotor motor(referenceDrive().motor);
  for (double omega : {0.0, 5.0, 10.4, 36.4})
    for (double V : {50.0, 400.0, 1000.0}) {
      const double I = motor.current(V, omega);
      EXPECT_NEAR(motor.fluxConstant(I) * omega + 0.05 * I, V, 1e-6 * V) << V << " V at " << omega << " rad/s";
    }
  EXPECT_NEAR(motor.current(65.0, 0.0), 1300.0, 1e-6);  // standstill: I = V/R
  EXPECT_EQ(motor.current(0.0, 10.0), 0.0);
  // Saturation: the flux constant rises towards k_sat.
  EXPECT_LT(motor.fluxConstant(400.0), motor.fluxConstant(1300.0));
  EXPECT_NEAR(motor.fluxConstant(1e7), 53.6, 0.01);
}

TEST(DcGeneratorDrive, GivesTheStartingEffortAndTheRatedPower) {
  const DcGeneratorDrive drive(referenceDrive());
  // 600 kN starting: 100 kN per axle = 53.35 kN·m at standstill.
  std::array<double, 6> still{};
  const double V_start = drive.voltageFor(600e3 * kRadius / 6.0, still);
  EXPECT_LT(V_start, 1300.0);
  DcGeneratorDrive held(referenceDrive());
  held.holdVoltage(V_start, still);
  EXPECT_NEAR(6.0 * held.torque_Nm(0) / kRadius, 600e3, 600.0);
  // 2900 kW at 70 km/h: the required voltage stays within the generator's limit.
  const double v = 70.0 / 3.6;
  std::array<double, 6> running;
  running.fill(v / kRadius);
  const double V_power = drive.voltageFor(2.9e6 / v * kRadius / 6.0, running);
  EXPECT_LT(V_power, 1300.0);
  held.holdVoltage(V_power, running);
  EXPECT_NEAR(6.0 * held.torque_Nm(0) / kRadius * v, 2.9e6, 3e3);
}

TEST(DcGeneratorDrive, ASlippingAxleLosesTorqueWhileTheOthersHold) {
  DcGeneratorDrive drive(referenceDrive());
  std::array<double, 6> omega;
  omega.fill(20.0 / 3.6 / kRadius);
  drive.holdVoltage(500.0, omega);
  const double I0 = drive.current_A(0), T0 = drive.torque_Nm(0), T_other = drive.torque_Nm(3);
  omega[0] *= 1.15;  // axle 1 slips: 15 % faster
  drive.holdVoltage(500.0, omega);
  EXPECT_LT(drive.current_A(0), 0.8 * I0);
  EXPECT_LT(drive.torque_Nm(0), 0.7 * T0);
  for (int m = 1; m < 6; ++m) EXPECT_NEAR(drive.torque_Nm(m), T_other, 1e-9) << "motor " << m + 1;
}

TEST(DcGeneratorDrive, ExcitationRegulatorRaisesTheVoltageWhenAnAxleSlips) {
  // With the regulator acting, the slipping axle's lost torque is partly made up by the others.
  DcGeneratorDrive drive(referenceDrive());
  std::array<double, 6> omega;
  omega.fill(10.4);
  for (int i = 0; i < 5000; ++i) drive.advance(40e3, omega, 1e-3);
  const double V_before = drive.voltage_V(), T_other_before = drive.torque_Nm(3);
  EXPECT_NEAR(drive.torque_Nm(0), 40e3, 10.0);
  omega[0] *= 1.2;
  for (int i = 0; i < 5000; ++i) drive.advance(40e3, omega, 1e-3);
  EXPECT_GT(drive.voltage_V(), V_before);
  EXPECT_LT(drive.torque_Nm(0), 40e3);
  EXPECT_GT(drive.torque_Nm(3), T_other_before);
  double mean = 0.0;
  for (int m = 0; m < 6; ++m) mean += drive.torque_Nm(m) / 6.0;
  EXPECT_NEAR(mean, 40e3, 10.0);
}

}  // namespace
}  // namespace locosim
