// locosim — the idealised AC torque-source drive (see torque_source_drive.h).
#include "powertrain/torque_source_drive.h"

namespace locosim {

TorqueSourceDrive::TorqueSourceDrive(const AxleGroups& groups, int axles, double motor_lag_s)
    : group_of_axle_(axles, 0), lags_(axles, FirstOrderLag(motor_lag_s)) {
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int a : groups[g]) group_of_axle_[a] = static_cast<int>(g);
}

void TorqueSourceDrive::advance(const double* group_command_Nm, const double*, double step_s) {
  if (step_s != step_s_) {  // the decay e^(−h/τ2) is computed once per step size
    for (FirstOrderLag& lag : lags_) lag.setStep(step_s);
    step_s_ = step_s;
  }
  for (std::size_t a = 0; a < lags_.size(); ++a) lags_[a].advanceFixed(group_command_Nm[group_of_axle_[a]]);
}

}  // namespace locosim
