// locosim — notch → tractive effort (see tractive_effort.h).
#include "powertrain/tractive_effort.h"

#include <algorithm>
#include <cmath>

namespace locosim {

double TractiveEffortCurve::effort(double notch, double speed_m_s) const {
  if (!(notch > 0.0)) return 0.0;
  const double line = (notch / 8.0) * max_tractive_effort_N - speed_slope_N_per_m_s * std::fabs(speed_m_s);
  const double power = (notch * notch / 64.0) * max_power_W;
  // F·v < power  ⇔  line < power / v; written without dividing by a possibly zero speed.
  const double effort = (line * std::fabs(speed_m_s) < power) ? line : power / std::fabs(speed_m_s);
  return std::max(0.0, effort);
}

bool TractiveEffortCurve::powerLimited(double notch, double speed_m_s) const {
  if (!(notch > 0.0)) return false;
  const double line = (notch / 8.0) * max_tractive_effort_N - speed_slope_N_per_m_s * std::fabs(speed_m_s);
  return line * std::fabs(speed_m_s) >= (notch * notch / 64.0) * max_power_W;
}

}  // namespace locosim
