// Test support: an independent evaluation of the Polach (2005) creep force, written the way
// the paper states it, for tests to compare the implementation against.
//   C = (3/8)·(G/a)·c11                 contact elasticity per unit area [N/m³] (Kalker)
//   ε = (2/3)·C·π·a²·b·|s| / (Q·μ)       gradient of the tangential stress
//   μ = μ_s·((1 − A)·e^(−B·|w|) + A)     friction falling with slip velocity w (6.14)
//   F = (2·Q·μ/π)·( kA·ε/(1 + (kA·ε)²) + arctan(kS·ε) ), with the sign of the creep
// This is not the code's form (6.16)–(6.17): a factor slip between the two shows here.
#pragma once

#include <cmath>

namespace locosim::test {

struct PolachReferenceData {
  double a, b, G, c11;                 // patch semi-axes [m], shear modulus [Pa], Kalker's C11 [-]
  double mu_s, A, B, kA, kS;           // friction data (SPEC Table 6.2 form)
};

inline double polachReferenceForce(const PolachReferenceData& d, double Q, double creep, double slip_velocity) {
  const double pi = std::acos(-1.0);
  const double mu = d.mu_s * ((1.0 - d.A) * std::exp(-d.B * std::fabs(slip_velocity)) + d.A);
  const double C = 3.0 / 8.0 * d.G / d.a * d.c11;
  const double eps = 2.0 / 3.0 * C * pi * d.a * d.a * d.b * std::fabs(creep) / (Q * mu);
  const double F = 2.0 * Q * mu / pi * (d.kA * eps / (1.0 + d.kA * eps * d.kA * eps) + std::atan(d.kS * eps));
  return creep < 0.0 ? -F : F;
}

/// SPEC §6 data, typed from the SPEC (not read from the code's tables).
inline PolachReferenceData specDry() { return {0.0052, 0.0164, 8.4e10, 4.1, 0.47, 0.44, 0.7, 0.6, 0.15}; }
inline PolachReferenceData specWet() { return {0.0052, 0.0164, 8.4e10, 4.1, 0.30, 0.38, 0.1, 0.29, 0.09}; }

}  // namespace locosim::test
