// locosim — the idealised AC drive (`ac_torque_source`): a torque source per axle.
// Owns: one first-order lag τ2 (6.7) per axle, through which each axle realises its group's
// torque command whatever its speed. Every axle of a group therefore gets the same torque:
// a bogie inverter modelled this way gives all three motors the torque of the command, and an
// axle that starts to slip keeps its torque until its controller reduces it. Kept to show
// what that assumption costs against `ac_induction` (docs/drives.md).
#pragma once

#include <vector>

#include "powertrain/first_order_lag.h"
#include "powertrain/traction_drive.h"

namespace locosim {

class TorqueSourceDrive : public TractionDrive {
 public:
  TorqueSourceDrive(const AxleGroups& groups, int axles, double motor_lag_s);

  void declareChannels(ChannelLayout&) override {}  // the axle torques are recorded by the model
  void advance(const double* group_command_Nm, const double* axle_speed_rad_s, double step_s) override;
  double axleTorque_Nm(int axle) const override { return lags_[axle].output(); }
  void writeChannels(double*) const override {}
  void writeAttributes(ResultSink& sink) const override { sink.setAttribute("/drive", "name", "ac_torque_source"); }

 private:
  std::vector<int> group_of_axle_;
  std::vector<FirstOrderLag> lags_;
  double step_s_ = -1.0;
};

}  // namespace locosim
