// locosim — the adhesion-curve study of SPEC Fig 6.4: tractive effort of one three-axle bogie
// against creep for DC locomotive control, AC bogie control and AC individual-axle control.
// Owns: the quasi-static operating points of a bogie whose three axles carry different loads
// (weight transfer), at a constant speed, swept over the traction demand. The demand is
// parameterised by the creep s_ref it gives the bogie's reference axle (the lightest, the
// first to slip, which the detection block picks):
//   DC locomotive control  the generator voltage that puts the reference axle at s_ref; every
//                          series motor on that voltage settles where its torque equals its
//                          axle's adhesion torque at its own creep (no torque redistribution);
//   AC bogie control       one inverter, equal torque on the three motors, set by the reference
//                          axle at s_ref: TE = 3·F_ref(s_ref);
//   AC individual control  each axle held at s_ref by its own inverter: TE = Σ F_i(s_ref).
// Steady state at constant speed: each axle's motor torque equals F_i·r.
#pragma once

#include <string>
#include <vector>

#include "contact/polach.h"
#include "powertrain/dc_series_motor.h"

namespace locosim {

struct AdhesionCurveStudy {
  std::string name, description, source_file;
  double speed_m_s = 0.0;
  double wheel_radius_m = 0.5335;
  std::vector<double> axle_loads_N;   ///< the bogie's three axle loads
  ContactPatch patch;
  PolachFriction friction;
  std::string condition;
  DcSeriesMotorParameters motor;
  double creep_min = 0.0, creep_max = 0.3, creep_step = 0.001;
};

struct AdhesionCurvePoint {
  double reference_creep = 0.0;
  double dc_locomotive_N = 0.0, ac_bogie_N = 0.0, ac_individual_N = 0.0;
  std::vector<double> dc_creep;       ///< each axle's creep under DC control
  double dc_voltage_V = 0.0;
};

/// Loads a study config (`study: adhesion_curves`); ConfigError for bad input.
AdhesionCurveStudy loadAdhesionCurveStudy(const std::string& path);
/// The curve points, one per reference creep.
std::vector<AdhesionCurvePoint> runAdhesionCurveStudy(const AdhesionCurveStudy& study);

}  // namespace locosim
