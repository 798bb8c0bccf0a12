// locosim — Heun's method (explicit trapezoidal rule, Simulink's ode2).
// Owns: one fixed step of x' = f(t, x):
//   k1 = f(t, x),  k2 = f(t + h, x + h·k1),  x ← x + h/2·(k1 + k2).
// `f(stage, t, x, dxdt)` is told the stage (0 or 1) so inputs held over the step (a torque
// at the start and at the end of the step) can be supplied per stage without recomputation.
// Second order: halving h divides the global error by four.
#pragma once

#include <array>
#include <cstddef>

namespace locosim {

template <std::size_t N, class Derivative>
void heunStep(std::array<double, N>& x, double t, double h, Derivative&& f) {
  std::array<double, N> k1, k2, predicted;
  f(0, t, x, k1);
  for (std::size_t i = 0; i < N; ++i) predicted[i] = x[i] + h * k1[i];
  f(1, t + h, predicted, k2);
  for (std::size_t i = 0; i < N; ++i) x[i] += 0.5 * h * (k1[i] + k2[i]);
}

}  // namespace locosim
