// locosim — slip (creep) estimation from wheel and ground speed (SPEC §2, 6.3 / 6.13).
// Owns: s_est = (ω·r − V) / V with the low-speed guard used everywhere in locosim:
// the denominator is max(|V|, V_floor), so creep stays finite at standstill. The same
// function gives the physical creep of a contact (with the true V) and the controller's
// estimate (with the measured V).
#pragma once

#include <algorithm>
#include <cmath>

namespace locosim {

/// Creep of a wheel rolling at surface speed `wheel_speed_m_s` = ω·r over ground moving at
/// `ground_speed_m_s` [-]; `speed_floor_m_s` > 0 is the guard near standstill.
inline double estimateCreep(double wheel_speed_m_s, double ground_speed_m_s, double speed_floor_m_s) {
  return (wheel_speed_m_s - ground_speed_m_s) / std::max(std::fabs(ground_speed_m_s), speed_floor_m_s);
}

}  // namespace locosim
