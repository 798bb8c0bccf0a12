// locosim — the signals every traction model records.
// Owns: the common output channels (time, vehicle, power plant, friction, per-axle traction
// and control signals) and their offsets in a row; per-axle channels have one column per
// axle, axle 1 (leading) first. Models add their own channels after these.
#pragma once

#include "io/channel_layout.h"

namespace locosim {

/// Offsets of the common signals in one output row.
struct TractionChannels {
  int time, speed, position, resistance, tractive_effort, notch, effort_demand, power_limited, condition;
  int omega, wheel_speed, creep, slip_velocity, creep_target, torque_ref, torque_command, torque;
  int creep_force, normal_load, mu_est, mu_max, active, torque_reduction;

  TractionChannels(ChannelLayout& l, int axles);
};

}  // namespace locosim
