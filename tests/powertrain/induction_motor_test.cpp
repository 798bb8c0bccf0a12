// Tests of the induction motor's equivalent circuit against references that do not use its
// flux form: the nameplate printed by scripts/design_induction_motor.py (docs/induction_motor.md),
// the Thevenin pull-out formulas of SPEC §9, Kloss's approximation, and the circuit's own
// Kirchhoff equations and power balance written out here in impedances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <utility>

#include "powertrain/induction_motor.h"

namespace locosim {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
const Complex kJ(0.0, 1.0);

// docs/induction_motor.md, "Parameters".
constexpr int kP = 2;
constexpr double kR1 = 0.075, kL1 = 3.1e-3, kLm = 40e-3, kR2 = 0.094, kL2 = 3.1e-3, kPsi = 4.8;
constexpr double kVmax = 1310.0;

InductionMotorParameters referenceMotor() {
  InductionMotorParameters p;
  p.pole_pairs = kP;
  p.stator_resistance_ohm = kR1;
  p.stator_leakage_H = kL1;
  p.magnetising_H = kLm;
  p.rotor_resistance_ohm = kR2;
  p.rotor_leakage_H = kL2;
  p.rated_flux_Vs = kPsi;
  return p;
}

double rpm(double n) { return n * 2.0 * kPi / 60.0; }
double hz(double f) { return 2.0 * kPi * f; }

/// Rotor speed for slip s at stator angular frequency ws.
double rotorSpeedAtSlip(double ws, double s) { return (1.0 - s) * ws / kP; }

/// The Thevenin equivalent seen by the rotor branch (SPEC §9), from the raw parameters.
struct Thevenin {
  double V, R, X;
};
Thevenin thevenin(double V, double ws) {
  const Complex z1(kR1, ws * kL1), zm(0.0, ws * kLm);
  const Complex vth = V * zm / (z1 + zm), zth = z1 * zm / (z1 + zm);
  return {std::abs(vth), zth.real(), zth.imag()};
}
double theveninPullOutSlip(double V, double ws) {
  const Thevenin t = thevenin(V, ws);
  return kR2 / std::hypot(t.R, t.X + ws * kL2);
}
double theveninPullOutTorque(double V, double ws) {
  const Thevenin t = thevenin(V, ws);
  return 3.0 * kP * t.V * t.V / (2.0 * ws * (t.R + std::hypot(t.R, t.X + ws * kL2)));
}

/// Maximum of f on [a, b] by a scan on n points and a golden-section refinement: {x, f(x)}.
std::pair<double, double> maximise(const std::function<double(double)>& f, double a, double b, int n = 2000) {
  int best = 0;
  double fbest = -1e300;
  for (int k = 0; k <= n; ++k) {
    const double v = f(a + (b - a) * k / n);
    if (v > fbest) fbest = v, best = k;
  }
  double lo = a + (b - a) * std::max(best - 1, 0) / n, hi = a + (b - a) * std::min(best + 1, n) / n;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::abs(hi); ++i) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (f(x1) > f(x2)) hi = x2; else lo = x1;
  }
  const double x = 0.5 * (lo + hi);
  return {x, f(x)};
}

// ---- a. The nameplate ------------------------------------------------------------------------

// The rated point as printed by scripts/design_induction_motor.py (520 kN at 20 km/h, rated
// flux): stator 658.5 V phase at 18.612 Hz, rotor 528.3 rpm.
TEST(InductionMotorNameplate, RatedPointGivesTheDocumentedTorquePowerSlipAndCurrent) {
  const InductionMotor motor(referenceMotor());
  const double V = 658.5, f = 18.612, n = 528.3;
  const double T = 8881.0, P = 491.3e3, s = 0.0539, f2 = 1.003, I = 359.1, pf = 0.773, eta = 0.896;
  const double ws = hz(f), wm = rpm(n);
  const MotorOperatingPoint op = motor.atVoltage(V, ws, wm);
  EXPECT_NEAR(op.torque_Nm, T, 0.02 * T);
  EXPECT_NEAR(op.torque_Nm * wm, P, 0.02 * P);
  EXPECT_NEAR(op.slip_frequency_rad_s / ws, s, 0.02 * s);
  EXPECT_NEAR(op.slip_frequency_rad_s / (2.0 * kPi), f2, 0.02 * f2);
  EXPECT_NEAR(op.current_A, I, 0.02 * I);
  EXPECT_NEAR(op.flux_Vs, kPsi, 0.02 * kPsi);
  // Power factor and efficiency (copper losses only) from the phasors: the voltage is the
  // phase reference, so the current's angle is −φ.
  EXPECT_NEAR(std::cos(std::arg(op.current)), pf, 0.02 * pf);
  const double p_in = 3.0 * (Complex(V) * std::conj(op.current)).real();
  EXPECT_NEAR(op.torque_Nm * wm / p_in, eta, 0.02 * eta);
}

// The starting point (600 kN at standstill) and a field-weakening point (70 km/h on the
// voltage limit) from the same output.
TEST(InductionMotorNameplate, StartingAndFieldWeakeningPointsGiveTheDocumentedTorque) {
  const InductionMotor motor(referenceMotor());
  const MotorOperatingPoint start = motor.atVoltage(67.2, hz(1.175), 0.0);
  EXPECT_NEAR(start.torque_Nm, 10247.0, 0.02 * 10247.0);
  EXPECT_NEAR(start.current_A, 411.4, 0.02 * 411.4);
  EXPECT_LT(start.current_A, 450.0);  // within the inverter's current limit
  const MotorOperatingPoint fw = motor.atVoltage(kVmax, hz(62.358), rpm(1849.0));
  EXPECT_NEAR(fw.torque_Nm, 2547.0, 0.02 * 2547.0);
  EXPECT_NEAR(fw.current_A, 171.4, 0.02 * 171.4);
  EXPECT_NEAR(fw.flux_Vs, 2.99, 0.02 * 2.99);
  EXPECT_NEAR(fw.slip_frequency_rad_s / (2.0 * kPi), 0.726, 0.02 * 0.726);
}

// ---- b. Pull-out at constant stator voltage and frequency --------------------------------------

void expectPullOutMatchesThevenin(double V, double ws) {
  const InductionMotor motor(referenceMotor());
  const auto torqueAtSlip = [&](double s) { return motor.atVoltage(V, ws, rotorSpeedAtSlip(ws, s)).torque_Nm; };
  const auto [s_max, t_max] = maximise(torqueAtSlip, 1e-4, 1.0);
  const double s_k = theveninPullOutSlip(V, ws), t_k = theveninPullOutTorque(V, ws);
  EXPECT_NEAR(t_max, t_k, 0.01 * t_k) << V << " V at " << ws / (2.0 * kPi) << " Hz";
  EXPECT_NEAR(s_max, s_k, 0.01 * s_k) << V << " V at " << ws / (2.0 * kPi) << " Hz";
  // The scan found an interior maximum, not an end of the range.
  EXPECT_GT(t_max, torqueAtSlip(0.5 * s_max));
  EXPECT_GT(t_max, torqueAtSlip(2.0 * s_max));
}

TEST(InductionMotorPullOut, AtRatedVoltageAt20kmhMatchesTheTheveninFormulas) {
  expectPullOutMatchesThevenin(658.5, hz(18.612));
}

TEST(InductionMotorPullOut, AtTheVoltageLimitAt70kmhMatchesTheTheveninFormulas) {
  expectPullOutMatchesThevenin(kVmax, hz(62.358));
}

// ---- c. Kloss and the constant-flux slope ------------------------------------------------------

// Small-slip slope dT/ds at constant V and f by central differences about s = 0.
double smallSlipSlope(double V, double ws) {
  const InductionMotor motor(referenceMotor());
  const double h = 1e-5;
  return (motor.atVoltage(V, ws, rotorSpeedAtSlip(ws, h)).torque_Nm -
          motor.atVoltage(V, ws, rotorSpeedAtSlip(ws, -h)).torque_Nm) / (2.0 * h);
}

TEST(InductionMotorKloss, SmallSlipSlopeAtConstantVoltageIsNearKloss) {
  // Kloss, T/T_k = 2/(s/s_k + s_k/s), gives dT/ds = 2·T_k/s_k at s → 0. The circuit's exact
  // slope is 3p·V_th²/(ω_s·R2'); with T_k and s_k of SPEC §9 Kloss's slope is that times
  // Z/(R_th + Z), Z = √(R_th² + (X_th + X2')²). It is exact only for R1 = 0 (R_th = 0): the
  // stator resistance makes it approximate, the more so at low frequency where Z is small
  // next to R_th (≈ 3 % low at 62 Hz, ≈ 8 % at 18.6 Hz).
  const auto klossError = [](double V, double ws) {
    const double kloss = 2.0 * theveninPullOutTorque(V, ws) / theveninPullOutSlip(V, ws);
    return kloss / smallSlipSlope(V, ws) - 1.0;
  };
  const double at62 = klossError(kVmax, hz(62.358));
  EXPECT_LT(std::abs(at62), 0.05);
  EXPECT_LT(at62, 0.0);  // Kloss underestimates the slope when R1 > 0
  // At 18.6 Hz the same approximation is worse: R1 is what makes it approximate.
  EXPECT_GT(std::abs(klossError(658.5, hz(18.612))), std::abs(at62));
}

TEST(InductionMotorKloss, SlopeAtConstantFluxIsThreePPsiSquaredOverR2) {
  const InductionMotor motor(referenceMotor());
  const double h = 1e-4;
  const double slope = (motor.torqueAtFlux(kPsi, h) - motor.torqueAtFlux(kPsi, -h)) / (2.0 * h);
  const double expected = 3.0 * kP * kPsi * kPsi / kR2;  // 1470.6 N·m per rad/s
  EXPECT_NEAR(slope, expected, 1e-6 * expected);
  // The constant-flux curve peaks at ω2_k = R2'/L2σ with 3pΨ²/(2L2σ) (found by a scan).
  const auto [w2, t] = maximise([&](double w) { return motor.torqueAtFlux(kPsi, w); }, 0.1, 200.0);
  EXPECT_NEAR(w2, kR2 / kL2, 1e-4 * kR2 / kL2);
  EXPECT_NEAR(t, 3.0 * kP * kPsi * kPsi / (2.0 * kL2), 1e-6 * t);
  EXPECT_NEAR(motor.pullOutSlipFrequency(), w2, 1e-4 * w2);
  EXPECT_NEAR(motor.pullOutTorqueAtFlux(kPsi), t, 1e-6 * t);
}

// ---- d. Inversion, Kirchhoff, power, degenerate cases --------------------------------------------

TEST(InductionMotorCircuit, SlipFrequencyForTorqueInvertsTorqueOnTheStableSide) {
  const InductionMotor motor(referenceMotor());
  const double w2k = kR2 / kL2;
  for (double psi : {kPsi, 2.0})
    for (double w2 : {1e-3, 0.1, 1.0, 2.0 * kPi, 15.0, 25.0, 0.999 * w2k}) {
      const double t = motor.torqueAtFlux(psi, w2);
      EXPECT_NEAR(motor.slipFrequencyForTorque(psi, t), w2, 1e-6 * w2k) << psi << " V·s, " << w2 << " rad/s";
      // The same torque also occurs on the unstable side, at ω2_k²/ω2: that root is not the one returned.
      EXPECT_NEAR(motor.torqueAtFlux(psi, w2k * w2k / w2), t, 1e-9 * t);
    }
  // At and above pull-out: ω2_k.
  const double t_k = 3.0 * kP * kPsi * kPsi / (2.0 * kL2);
  EXPECT_NEAR(motor.slipFrequencyForTorque(kPsi, t_k), w2k, 1e-9 * w2k);
  EXPECT_NEAR(motor.slipFrequencyForTorque(kPsi, 1.5 * t_k), w2k, 1e-9 * w2k);
  EXPECT_NEAR(motor.slipFrequencyForTorque(kPsi, 0.9999 * t_k), w2k, 0.02 * w2k);
  EXPECT_LT(motor.slipFrequencyForTorque(kPsi, 0.9999 * t_k), w2k);
  // No torque, no slip.
  EXPECT_EQ(motor.slipFrequencyForTorque(kPsi, 0.0), 0.0);
  EXPECT_EQ(motor.slipFrequencyForTorque(kPsi, -100.0), 0.0);
}

TEST(InductionMotorCircuit, CurrentSatisfiesKirchhoffAndTheAirGapPowerGivesTheTorque) {
  const InductionMotor motor(referenceMotor());
  struct Case { double V, f_hz, rpm; };
  // Rated point, field weakening, near pull-out, standstill, generating (negative slip).
  for (const Case c : {Case{658.5, 18.612, 528.3}, Case{kVmax, 62.358, 1849.0}, Case{kVmax, 62.358, 1800.0},
                       Case{67.2, 1.175, 0.0}, Case{kVmax, 62.358, 1900.0}}) {
    const double ws = hz(c.f_hz), wm = rpm(c.rpm), w2 = ws - kP * wm;
    const Complex V(c.V, 0.0);
    const MotorOperatingPoint op = motor.atVoltage(V, ws, wm);
    ASSERT_NE(w2, 0.0);
    EXPECT_NEAR(op.slip_frequency_rad_s, w2, 1e-12 * ws);
    EXPECT_NEAR(op.current_A, std::abs(op.current), 1e-12 * op.current_A);
    // Stator mesh: V = (R1 + jω_s·L1σ)·I1 + E, E = jω_s·Ψ.
    const Complex I1 = op.current;
    const Complex E = V - Complex(kR1, ws * kL1) * I1;
    EXPECT_NEAR(std::abs(E) / ws, op.flux_Vs, 1e-9 * op.flux_Vs) << c.rpm << " rpm";
    // Air-gap node: I1 = E/(jω_s·Lm) + E/(R2'·ω_s/ω2 + jω_s·L2σ).
    const Complex Im = E / (kJ * ws * kLm);
    const Complex I2 = E / Complex(kR2 * ws / w2, ws * kL2);
    EXPECT_LT(std::abs(I1 - (Im + I2)), 1e-9 * std::abs(I1)) << c.rpm << " rpm";
    // Air-gap power P_ag = 3·|I2|²·R2'/s is the torque times the synchronous speed ω_s/p.
    const double p_ag = 3.0 * std::norm(I2) * kR2 * ws / w2;
    EXPECT_NEAR(op.torque_Nm * ws / kP, p_ag, 1e-9 * std::abs(p_ag)) << c.rpm << " rpm";
    // Power balance: input = stator copper loss + air-gap power.
    const double p_in = 3.0 * (V * std::conj(I1)).real();
    EXPECT_NEAR(p_in, 3.0 * std::norm(I1) * kR1 + p_ag, 1e-9 * std::abs(p_in)) << c.rpm << " rpm";
  }
  EXPECT_LT(motor.atVoltage(kVmax, hz(62.358), rpm(1900.0)).torque_Nm, 0.0);  // above synchronous: generating
}

TEST(InductionMotorCircuit, StandstillAndZeroSlipAreFinite) {
  const InductionMotor motor(referenceMotor());
  // Standstill on AC (s = 1): the input impedance R1 + jX1 + jXm ∥ (R2' + jX2').
  const double ws = hz(2.0), V = 100.0;
  const Complex zm(0.0, ws * kLm), z2(kR2, ws * kL2);
  const Complex I1 = V / (Complex(kR1, ws * kL1) + zm * z2 / (zm + z2));
  const MotorOperatingPoint still = motor.atVoltage(V, ws, 0.0);
  EXPECT_LT(std::abs(still.current - I1), 1e-9 * std::abs(I1));
  EXPECT_GT(still.torque_Nm, 0.0);
  EXPECT_TRUE(std::isfinite(still.torque_Nm));
  // Standstill on DC (ω_s = 0, ω2 = 0): the current is V/R1, no torque, finite flux V·Lm/R1.
  const MotorOperatingPoint dc = motor.atVoltage(V, 0.0, 0.0);
  EXPECT_NEAR(dc.current.real(), V / kR1, 1e-9 * V / kR1);
  EXPECT_NEAR(dc.current.imag(), 0.0, 1e-9);
  EXPECT_EQ(dc.torque_Nm, 0.0);
  EXPECT_NEAR(dc.flux_Vs, V * kLm / kR1, 1e-9 * V * kLm / kR1);
  // Synchronous speed (s = 0): the rotor branch is open, I1 = V/(R1 + jω_s(L1σ + Lm)), T = 0.
  const double w = hz(50.0);
  const MotorOperatingPoint sync = motor.atVoltage(kVmax, w, w / kP);
  const Complex I0 = kVmax / Complex(kR1, w * (kL1 + kLm));
  EXPECT_EQ(sync.slip_frequency_rad_s, 0.0);
  EXPECT_LT(std::abs(sync.current - I0), 1e-9 * std::abs(I0));
  EXPECT_EQ(sync.torque_Nm, 0.0);
  EXPECT_NEAR(sync.flux_Vs, std::abs(I0) * kLm, 1e-9 * sync.flux_Vs);
  // The per-flux forms at zero slip: only the magnetising current.
  EXPECT_NEAR(std::abs(motor.currentPerFlux(0.0) - Complex(1.0 / kLm)), 0.0, 1e-12 / kLm);
  EXPECT_EQ(motor.torqueAtFlux(kPsi, 0.0), 0.0);
}

}  // namespace
}  // namespace locosim
