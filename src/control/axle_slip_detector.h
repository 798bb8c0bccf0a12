// locosim — slip of each axle without a ground-speed sensor (starting and safety strategies).
// Owns: the slip signal s_i that stands in for the creep estimate in the PI slip controllers
// while the radar is not used. From the axles' surface speeds v_i = ω_i·r (measured ω, nominal
// r) and the wheel-based ground speed V̂ (control/wheel_based_speed_estimator.h):
//   speed term         (v_i − V̂) / max(V̂, V_floor)          — V̂ rises by at most the achievable
//                      acceleration a_lim, so an axle accelerating faster than a_lim builds up
//                      this term, and so does an axle faster than the slowest one;
//   acceleration term  max(0, a_i − a_slowest − Δa) · W / max(V̂, V_floor)
//                      with a_i = (v_i(t) − v_i(t − W)) / W over the window W and a_slowest the
//                      acceleration of the slowest axle: an axle accelerating faster than the
//                      slowest one by more than the threshold Δa is caught before its speed
//                      difference has grown (the speed it gains over the window beyond Δa·W);
//   s_i = speed term + acceleration term.
// V_floor is the caller's: the creep speed floor, or a larger one (the supervisor's
// slip_speed_floor) that lowers the gain of the slip control at standstill.
// The PI controllers act on s_i against their creep targets as on the radar-based estimate.
#pragma once

#include <array>
#include <vector>

namespace locosim {

class AxleSlipDetector {
 public:
  static constexpr int kAxles = 6;
  /// `window_s` ≥ one sample (rounded to whole samples), `threshold_m_s2` = Δa ≥ 0.
  AxleSlipDetector(double sample_period_s, double window_s, double threshold_m_s2);

  /// One sample: the slip signal of each axle.
  const std::array<double, kAxles>& update(const std::array<double, kAxles>& axle_speed_m_s, double ground_estimate_m_s,
                                           double speed_floor_m_s);

  const std::array<double, kAxles>& acceleration_m_s2() const { return acceleration_; }
  const std::array<double, kAxles>& signal() const { return signal_; }

 private:
  double sample_period_s_;
  double threshold_m_s2_;
  int window_samples_;
  std::vector<std::array<double, kAxles>> history_;  ///< ring buffer of the last window+1 samples
  std::size_t newest_ = 0;
  int filled_ = 0;
  std::array<double, kAxles> acceleration_{};
  std::array<double, kAxles> signal_{};
};

}  // namespace locosim
