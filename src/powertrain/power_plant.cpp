// locosim — power plant (see power_plant.h).
#include "powertrain/power_plant.h"

#include <algorithm>
#include <cmath>

namespace locosim {

PowerPlant::PowerPlant(const PowerPlantParameters& parameters, int motorised_axles, double wheel_radius_m,
                       double step_s)
    : parameters_(parameters),
      wheel_radius_m_(wheel_radius_m),
      motorised_axles_(motorised_axles),
      alternator_(parameters.alternator_lag_s) {
  alternator_.setStep(step_s);
}

double PowerPlant::demandedEffort(double notch, double speed_m_s) const {
  double effort = parameters_.curve.effort(notch, speed_m_s);
  if (std::isfinite(parameters_.speed_limit_m_s)) {
    const double margin = parameters_.speed_limit_m_s - std::fabs(speed_m_s);
    effort *= std::clamp(margin / parameters_.speed_limit_band_m_s, 0.0, 1.0);
  }
  return effort;
}

double PowerPlant::limitTorque(double torque_Nm) const {
  return std::clamp(torque_Nm, 0.0, parameters_.motor_torque_limit_Nm);
}

void PowerPlant::advance(double effort_N) { alternator_.advanceFixed(effort_N * wheel_radius_m_ / motorised_axles_); }

}  // namespace locosim
