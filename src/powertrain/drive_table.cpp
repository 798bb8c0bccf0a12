// locosim — the table of drives (see drive_table.h).
#include "powertrain/drive_table.h"

#include <functional>
#include <stdexcept>

#include "powertrain/torque_source_drive.h"

namespace locosim {
namespace {

struct DriveEntry {
  const char* name;
  /// Empty if the drive can serve the topology, else why not.
  std::function<std::string(const AxleGroups&, int axles)> refusal;
  std::function<std::unique_ptr<TractionDrive>(const DriveSettings&, const AxleGroups&, int axles)> make;
};

std::string anyTopology(const AxleGroups&, int) { return ""; }

const std::vector<DriveEntry>& table() {
  static const std::vector<DriveEntry> entries = {
      {"ac_torque_source", anyTopology,
       [](const DriveSettings& s, const AxleGroups& g, int axles) -> std::unique_ptr<TractionDrive> {
         return std::make_unique<TorqueSourceDrive>(g, axles, s.motor_lag_s);
       }},
      {"ac_induction", anyTopology,
       [](const DriveSettings& s, const AxleGroups& g, int axles) -> std::unique_ptr<TractionDrive> {
         return std::make_unique<InductionDrive>(s.induction, g, axles, s.motor_lag_s);
       }},
      {"dc_series_parallel",
       [](const AxleGroups& g, int axles) -> std::string {
         if (axles != DcGeneratorDrive::kMotors)
           return "needs the six motors of model: locomotive on one generator";
         if (g.size() != 1)
           return "its six motors share one generator, so only locomotive control (one command to the generator) "
                  "makes physical sense; use ac_induction or ac_torque_source for bogie or axle control";
         return "";
       },
       [](const DriveSettings& s, const AxleGroups&, int) -> std::unique_ptr<TractionDrive> {
         return std::make_unique<DcGeneratorDrive>(s.dc, s.motor_torque_limit_Nm);
       }},
  };
  return entries;
}

const DriveEntry& entry(const std::string& name) {
  for (const DriveEntry& e : table())
    if (name == e.name) return e;
  throw std::invalid_argument("unknown drive '" + name + "'; valid are: " + tractionDriveNames());
}

}  // namespace

std::string tractionDriveNames() {
  std::string names;
  for (const DriveEntry& e : table()) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

std::string tractionDriveRefusal(const std::string& name, const AxleGroups& groups, int axles) {
  return entry(name).refusal(groups, axles);
}

std::unique_ptr<TractionDrive> makeTractionDrive(const DriveSettings& settings, const AxleGroups& groups, int axles) {
  const DriveEntry& e = entry(settings.name);
  const std::string refusal = e.refusal(groups, axles);
  if (!refusal.empty()) throw std::invalid_argument("drive " + settings.name + ": " + refusal);
  return e.make(settings, groups, axles);
}

}  // namespace locosim
