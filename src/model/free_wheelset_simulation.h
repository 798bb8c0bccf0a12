// locosim — one free wheelset rolling on straight track (docs/wheel_rail_contact.md,
// "Contact forces of a moving wheelset": the kinematic-oscillation check).
// Owns: the Simbody system of a single wheelset body on a free mobilizer (six degrees of
// freedom) under gravity and the rails' forces from wheelsetRailContact, started rolling at a
// lateral displacement, integrated with error control, sampled at a fixed period.
// Ground frame: x forward along the track, y left, z up; the track's rail tops at z = 0.
#pragma once

#include <array>
#include <vector>

#include "contact/polach.h"
#include "contact/wheelset_contact_table.h"
#include "contact/wheelset_rail_contact.h"

namespace locosim {

struct FreeWheelsetSettings {
  double mass_kg = 1500.0;
  double roll_yaw_inertia_kg_m2 = 800.0;   ///< I_xx = I_zz
  double spin_inertia_kg_m2 = 100.0;       ///< I_yy, about the axle
  double speed_m_s = 5.0;                  ///< initial forward speed (then coasting)
  double initial_lateral_m = 0.003;        ///< initial y at the rigid-contact pose
  double duration_s = 6.0;
  double sample_period_s = 1e-3;
  double accuracy = 1e-6;                  ///< integrator's relative accuracy
  double gravity_m_s2 = 9.81;
  std::array<PolachFriction, 2> friction{};  ///< left, right
  WheelsetContactSettings contact;         ///< vertical offsets are set from the static load
};

struct FreeWheelsetSample {
  double time_s = 0.0, x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, roll_rad = 0.0, height_m = 0.0;
  double speed_m_s = 0.0, Q_left_N = 0.0, Q_right_N = 0.0, lateral_force_N = 0.0;
};

struct FreeWheelsetRun {
  std::vector<FreeWheelsetSample> samples;
  double wall_time_s = 0.0;
  long steps = 0;
};

/// Runs the free wheelset. Each wheel's vertical offset is staticOffset() of half the weight
/// at the table's centred height. Throws SimulationError when the wheelset leaves the table.
FreeWheelsetRun simulateFreeWheelset(const WheelsetContactTable& table, const FreeWheelsetSettings& settings);

}  // namespace locosim
