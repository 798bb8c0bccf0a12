// locosim — the adhesion optimum of a Polach curve.
// Owns: the largest creep force a wheel can transmit at a given load, speed and condition
// (the "maximum possible traction coefficient" of the reference study), the creep where it
// occurs, and the grid search of SPEC §7 Case 2 (best creep in {0, 0.01, …, 1}).
// Pure functions plus a small cache for per-step use in a simulation loop.
#pragma once

#include "contact/polach.h"

namespace locosim {

struct AdhesionOptimum {
  double creep = 0.0;        ///< creep at the force maximum [-]
  double force_N = 0.0;      ///< maximum creep force of one wheel [N]
  double coefficient = 0.0;  ///< force_N / normal load [-]
};

/// Maximum of the Polach force over creep ∈ (0, max_creep] at ground speed `speed_m_s`
/// (slip velocity w = creep·speed). Coarse logarithmic scan, then golden-section refinement:
/// creep resolved to about 1e-6.
AdhesionOptimum findAdhesionOptimum(double normal_load_N, double speed_m_s, const ContactPatch& patch,
                                    const PolachFriction& friction, double max_creep = 1.0);

/// The creep on the grid {0, step, 2·step, …, max} that maximises the Polach force at
/// `speed_m_s` (SPEC §7, Case 2 above 45 km/h). Ties go to the smaller creep.
double bestGridCreep(double normal_load_N, double speed_m_s, const ContactPatch& patch,
                     const PolachFriction& friction, double grid_step, double grid_max);

/// Remembers the last adhesion optimum and recomputes it only when the load, speed or
/// condition moves by more than a resolution. For the mu_max output signal.
class AdhesionOptimumCache {
 public:
  /// `speed_resolution_m_s` and `load_resolution_N` are the quantisation steps of the inputs.
  explicit AdhesionOptimumCache(double speed_resolution_m_s = 0.05, double load_resolution_N = 10.0)
      : speed_resolution_(speed_resolution_m_s), load_resolution_(load_resolution_N) {}

  const AdhesionOptimum& get(double normal_load_N, double speed_m_s, int condition,
                             const ContactPatch& patch, const PolachFriction& friction);

 private:
  // The last few keys' optima, so inputs that flicker across a key's boundary (a load swinging
  // by a few hundred newtons about it) do not search again at each flicker.
  struct Entry {
    long long speed_key = -1, load_key = -1;
    int condition = -1;
    AdhesionOptimum value;
  };
  static constexpr int kEntries = 4;
  double speed_resolution_;
  double load_resolution_;
  Entry entries_[kEntries];
  int last_ = 0;                                 // the entry the last call returned
  int next_ = 0;                                 // the entry the next new key replaces
  double last_speed_ = 0.0, last_load_ = -1.0;  // the last call's inputs (condition: its entry's)
};

}  // namespace locosim
