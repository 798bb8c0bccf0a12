// locosim — the ground speed estimated from the axle speeds alone (starting and safety strategies).
// Owns: V̂_k = max(0, min(V̂_{k−1} + a_lim·T, min_i v_i)), v_i = ω_i·r of axle i (measured ω,
// nominal r), V̂_0 = max(0, min_i v_i), and for a settling time at the start V̂ = max(0, min_i v_i)
// without the rise limit, while the sensors' first readings settle (a counting gate filling,
// the period measurement's first edges): traction is forward, so a wheel read turning backwards
// (a rolling-back axle at standstill, a sensor's count of −1) does not take the estimate below 0. Under traction every wheel turns at least as fast as the ground moves
// (creep ≥ 0), so the slowest axle is an upper bound of the true speed V; the rise limited to
// the achievable acceleration a_lim ≥ dV/dt keeps the estimate from following axles that all
// slip together. By induction V ≤ V̂ ≤ V·(1 + s_slowest) while the train accelerates by at
// most a_lim (x forward, speeds positive forward, SI units).
#pragma once

#include <array>

namespace locosim {

class WheelBasedSpeedEstimator {
 public:
  /// `sample_period_s` > 0: the time between updates; for the first `settling_s` (rounded to
  /// whole samples) the estimate follows the slowest axle without the rise limit.
  explicit WheelBasedSpeedEstimator(double sample_period_s, double settling_s = 0.0)
      : sample_period_s_(sample_period_s),
        settling_samples_(static_cast<long long>(settling_s / sample_period_s + 0.5)) {}

  /// One sample of the axles' surface speeds [m/s] with the acceleration limit a_lim ≥ 0 [m/s²];
  /// returns the estimate [m/s].
  template <std::size_t N>
  double update(const std::array<double, N>& axle_speed_m_s, double acceleration_limit_m_s2) {
    double slowest = axle_speed_m_s[0];
    for (double v : axle_speed_m_s) slowest = v < slowest ? v : slowest;
    if (samples_ <= settling_samples_) {
      estimate_m_s_ = slowest > 0.0 ? slowest : 0.0;
      ++samples_;
    } else {
      const double limited = estimate_m_s_ + acceleration_limit_m_s2 * sample_period_s_;
      estimate_m_s_ = slowest < limited ? slowest : limited;
      if (estimate_m_s_ < 0.0) estimate_m_s_ = 0.0;
    }
    return estimate_m_s_;
  }

  double estimate_m_s() const { return estimate_m_s_; }

 private:
  double sample_period_s_;
  double estimate_m_s_ = 0.0;
  long long settling_samples_;
  long long samples_ = 0;
};

}  // namespace locosim
