// locosim — PI slip controller (see pi_slip_controller.h).
#include "control/pi_slip_controller.h"

#include <algorithm>

namespace locosim {

double PiSlipController::update(double creep_target, double creep_estimate, double reference_torque_Nm) {
  const double error = creep_target - creep_estimate;       // (6.22)
  const double excess = std::min(error, 0.0);               // (6.23)–(6.24)
  if (gains_.ki_Nm_per_s > 0.0) {
    double next = std::min(integral_ + error * sample_period_s_, 0.0);
    // Do not wind below the point where the reduction already removes the whole reference.
    const double floor = -std::max(reference_torque_Nm, 0.0) / gains_.ki_Nm_per_s;
    if (next < floor && next < integral_) next = std::max(integral_, floor);
    integral_ = next;
  }
  const double reduction = std::min(gains_.kp_Nm * excess + gains_.ki_Nm_per_s * integral_, 0.0);  // (6.25)
  active_ = reduction < 0.0;
  return reduction;
}

}  // namespace locosim
