// locosim — notch → tractive effort characteristic (SPEC §3, equations 6.4 and 6.5).
// Owns: the locomotive's demanded tractive effort at the rail for a notch and a speed:
//   notch line      F = (N/8)·TE_max − k_f·v          (6.4)
//   power hyperbola F = (N²/64)·P_max / v              (6.5)
// The book switches branches with a test on the previous step's F·v; taking the smaller of
// the two is the same curve without the one-step delay (and without sticking on the
// hyperbola when the speed falls). Never negative (no dynamic braking here).
#pragma once

namespace locosim {

struct TractiveEffortCurve {
  double max_tractive_effort_N = 0.0;   ///< TE_max at notch 8, standstill [N]
  double max_power_W = 0.0;             ///< P_max at the rail, notch 8 [W]
  double speed_slope_N_per_m_s = 0.0;   ///< k_f [N/(m/s)]

  /// Demanded tractive effort [N] for notch N ∈ [0, 8] at ground speed v [m/s].
  double effort(double notch, double speed_m_s) const;
  /// True where the power hyperbola, not the notch line, bounds the effort.
  bool powerLimited(double notch, double speed_m_s) const;
};

}  // namespace locosim
