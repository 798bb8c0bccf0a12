// locosim — the adhesion-curve study of SPEC Fig 6.4: tractive effort of one three-axle bogie
// against creep for DC locomotive control, AC bogie control (induction motors on one
// inverter, and the equal-torque idealisation) and AC individual-axle control.
// Owns: the quasi-static operating points of a bogie whose three axles carry different loads
// (weight transfer), at a constant speed, swept over the traction demand, each from its drive
// model in equilibrium (every axle's motor torque equals its adhesion torque F_i·r at its own
// creep). The demand is parameterised by the creep s_ref it gives the bogie's reference axle
// (the lightest, the first to slip, which the detection block picks):
//   DC locomotive control   the generator voltage that puts the reference axle at s_ref; every
//                           series motor on that voltage settles where its torque equals its
//                           axle's adhesion torque (no torque redistribution);
//   AC bogie, ac_induction  the inverter command (slip frequency on the reference rotor of
//                           induction_drive.frequency_reference) that puts the reference axle at
//                           s_ref; each motor on that stator voltage and frequency settles at its
//                           own creep;
//   AC bogie, ac_torque_source  equal torque on the three motors, set by the reference axle:
//                           every axle gives F_ref(s_ref), TE = 3·F_ref(s_ref);
//   AC individual control   each axle held at s_ref by its own inverter: TE = Σ F_i(s_ref).
#pragma once

#include <string>
#include <vector>

#include "contact/polach.h"
#include "powertrain/dc_series_motor.h"
#include "powertrain/induction_drive.h"

namespace locosim {

/// The most reference-creep points a study grid may have (as `locosim curve`).
constexpr double kMaxAdhesionCurvePoints = 1e6;

struct AdhesionCurveStudy {
  std::string name, description, source_file;
  double speed_m_s = 0.0;
  double wheel_radius_m = 0.5335;
  std::vector<double> axle_loads_N;   ///< the bogie's three axle loads
  ContactPatch patch;
  PolachFriction friction;
  std::string condition;
  DcSeriesMotorParameters motor;
  InductionDriveParameters induction;
  double creep_min = 0.0, creep_max = 0.3, creep_step = 0.001;
};

struct AdhesionCurvePoint {
  double reference_creep = 0.0;
  double dc_locomotive_N = 0.0, ac_bogie_induction_N = 0.0, ac_bogie_torque_source_N = 0.0, ac_individual_N = 0.0;
  std::vector<double> dc_creep;         ///< each axle's creep under DC control
  double dc_voltage_V = 0.0;
  std::vector<double> induction_creep;  ///< each axle's creep on the bogie inverter (NaN: out of reach)
  std::vector<double> induction_torque_Nm;  ///< each axle's motor torque at the axle
  double induction_frequency_Hz = 0.0;  ///< the inverter's stator frequency
};

/// Loads a study config (`study: adhesion_curves`); ConfigError for bad input.
AdhesionCurveStudy loadAdhesionCurveStudy(const std::string& path);
/// The curve points, one per reference creep.
std::vector<AdhesionCurvePoint> runAdhesionCurveStudy(const AdhesionCurveStudy& study);

}  // namespace locosim
