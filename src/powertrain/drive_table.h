// locosim — the drives locosim knows, by name (see traction_drive.h for what a drive is).
// Owns: the settings every drive may read and the name → factory table:
//   ac_torque_source    idealised AC drive: every axle realises its group's command through
//                       the first-order lag τ2 (6.7), whatever its speed (equal torque in a group);
//   ac_induction        induction motors with one inverter per controlled group (Fig 6.5: per
//                       axle, per bogie or one for the locomotive), each motor's torque following
//                       its own slip frequency;
//   dc_series_parallel  series-wound DC motors on one traction generator (locomotive control only).
#pragma once

#include <memory>
#include <string>

#include "powertrain/dc_generator_drive.h"
#include "powertrain/induction_drive.h"
#include "powertrain/traction_drive.h"

namespace locosim {

/// Everything any drive may need; each drive reads its own part.
struct DriveSettings {
  std::string name = "ac_torque_source";
  double motor_lag_s = 0.033;            ///< τ2 of the inverter + motor (6.7) [s]
  double motor_torque_limit_Nm = 0.0;    ///< per-motor torque limit at the axle [N·m]
  DcGeneratorDriveParameters dc;         ///< dc_series_parallel
  InductionDriveParameters induction;    ///< ac_induction
};

/// The valid drive names, "ac_torque_source, ac_induction, dc_series_parallel".
std::string tractionDriveNames();
/// Empty if drive `name` can serve `groups` on `axles` axles, else why not (a sentence);
/// std::invalid_argument (listing the valid names) for an unknown name.
std::string tractionDriveRefusal(const std::string& name, const AxleGroups& groups, int axles);
/// Builds drive `settings.name` for `groups` on `axles` axles; std::invalid_argument for an
/// unknown name or a topology the drive cannot serve (the refusal above).
std::unique_ptr<TractionDrive> makeTractionDrive(const DriveSettings& settings, const AxleGroups& groups, int axles);

}  // namespace locosim
