// locosim — units and physical constants.
// Owns: the few constants and unit conversions used at the edges of the program.
// Everything inside locosim is SI (m, s, kg, N, N·m, rad, W). Speeds in km/h exist
// only in config keys and CLI options named *_kmh and are converted here.
// Frames: x forward (direction of travel), y left, z up.
#pragma once

namespace locosim {

/// Gravitational acceleration [m/s²]. 9.81 as in the reference study (SPEC §6: axle load
/// 219 kN for 134 t on six axles gives Q = 109 545 N per wheel).
constexpr double kGravity = 9.81;

constexpr double kPi = 3.14159265358979323846;

/// km/h → m/s.
constexpr double kmhToMps(double speed_kmh) { return speed_kmh / 3.6; }
/// m/s → km/h.
constexpr double mpsToKmh(double speed_mps) { return speed_mps * 3.6; }

}  // namespace locosim
