// locosim — rail cleaning by the passing wheels, and sanding at the leading axle.
// Owns: the per-wheel cleaning level c and sand level σ [1] from the wheels' positions along
// the track and the direction of travel, and the Polach parameters a wheel then sees, blended
// from its scheduled condition towards a limit condition (cleaning) and a sanded condition
// (sanding). docs/rail_cleaning.md states the model, its sources and its limits.
//   Cleaning: each wheel that passes a point of its rail removes a fraction η of the
//   contamination left there; the effect recovers (re-contaminates) with the distance d the
//   passing wheel has travelled since, as exp(−d/L). Wheel k sees
//     c_k = 1 − Π_{j ahead of k on the same rail} (1 − η·exp(−d_jk/L)).
//   Sanding: the sander in front of the leading axle lays sand of level σ_0 on both rails; the
//   wheel at distance d behind the leading axle sees σ_k = σ_0·exp(−d/L_sand).
//   Cleaning blends every Polach parameter p (μ_s, A, B, k_A, k_S) linearly, continuous in c:
//     p_clean = (1 − c)·p_condition + c·p_limit.
//   Sand only raises the friction: each parameter moves by σ towards the sanded one only in the
//   direction that raises friction (μ_s, A, k_A, k_S up, B down), continuous in σ:
//     p = p_clean + σ·max(0, p_sanded − p_clean)   (B: min instead of max).
// Frame: positions along the track [m], forward (direction of travel +1) increasing.
#pragma once

#include <limits>
#include <vector>

#include "contact/polach.h"

namespace locosim {

struct SandingSettings {
  bool enabled = false;
  double from_s = 0.0;                                         ///< sander on from this time [s]
  double until_s = std::numeric_limits<double>::infinity();    ///< … until this time [s]
  double level_at_leading_axle = 1.0;                          ///< σ_0 [1], 0…1
  double recovery_length_m = 20.0;                             ///< L_sand [m]
  int condition = -1;                                          ///< FrictionLibrary index of the sanded condition
};

struct RailCleaningSettings {
  bool enabled = false;
  double efficiency = 0.3;            ///< η, the fraction of the contamination one wheel removes [1]
  double recovery_length_m = 20.0;    ///< L [m]
  int limit_condition = -1;           ///< FrictionLibrary index of the clean-rail condition (e.g. "dry")
  SandingSettings sanding;
  bool active() const { return enabled || sanding.enabled; }
};

/// c_k for each wheel of one rail: `positions` [m] along the track, `direction` +1 running
/// towards increasing position, −1 the other way. A wheel is ahead of k if (x_j − x_k)·direction > 0.
std::vector<double> railCleaningLevels(const std::vector<double>& positions, double direction, double efficiency,
                                       double recovery_length_m);

/// σ_k for each wheel: σ_0·exp(−d_k/L), d_k the distance behind the foremost wheel.
std::vector<double> sandLevels(const std::vector<double>& positions, double direction, double level_at_leading,
                               double recovery_length_m);

/// (1 − weight)·a + weight·b for each Polach parameter; weight in 0…1.
PolachFriction blendFriction(const PolachFriction& a, const PolachFriction& b, double weight);

/// `a` moved by `weight` towards `b` in the parameters where `b` has more friction (μ_s, A,
/// k_A, k_S larger, B smaller); the others kept.
PolachFriction raiseFriction(const PolachFriction& a, const PolachFriction& b, double weight);

/// The friction state of the wheels of one locomotive, updated at each force evaluation.
class RailSurfaceConditions {
 public:
  RailSurfaceConditions() = default;
  /// `friction`: the library's parameters by condition index; `wheels_per_rail` wheels on each of 2 rails.
  RailSurfaceConditions(const RailCleaningSettings& settings, std::vector<PolachFriction> friction, int wheels_per_rail);

  bool active() const { return settings_.active(); }
  /// Recomputes the levels for wheels at `positions` (index = wheel along the rail, the same on
  /// both rails: the wheels of one axle sit at one position) at time `time_s`, running with
  /// `velocity_m_s` along +position (its sign gives the direction; at rest the last one holds).
  void update(double time_s, const std::vector<double>& positions, double velocity_m_s);
  /// The Polach parameters of wheel `index` along the rail whose scheduled condition is `condition`
  /// (the condition's own while neither cleaning nor sanding is on; the levels are then 0).
  PolachFriction friction(int index, int condition) const;
  double cleaningLevel(int index) const { return cleaning_[index]; }
  double sandLevel(int index) const { return sand_[index]; }

 private:
  RailCleaningSettings settings_;
  std::vector<PolachFriction> friction_;
  std::vector<double> cleaning_, sand_;
  double direction_ = 1.0;
};

}  // namespace locosim
