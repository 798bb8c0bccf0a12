// locosim — slip of each axle without a ground-speed sensor (see axle_slip_detector.h).
#include "control/axle_slip_detector.h"

#include <algorithm>
#include <cmath>

namespace locosim {

AxleSlipDetector::AxleSlipDetector(double sample_period_s, double window_s, double threshold_m_s2)
    : sample_period_s_(sample_period_s),
      threshold_m_s2_(threshold_m_s2),
      window_samples_(std::max(1, static_cast<int>(std::lround(window_s / sample_period_s)))),
      history_(static_cast<std::size_t>(window_samples_) + 1) {}

const std::array<double, AxleSlipDetector::kAxles>& AxleSlipDetector::update(const std::array<double, kAxles>& v,
                                                                             double ground_estimate_m_s,
                                                                             double speed_floor_m_s) {
  newest_ = (newest_ + 1) % history_.size();
  history_[newest_] = v;
  filled_ = std::min(filled_ + 1, window_samples_ + 1);
  const int span = filled_ - 1;  // samples between the oldest kept and the newest
  const std::array<double, kAxles>& oldest = history_[(newest_ + history_.size() - span) % history_.size()];
  const double window = span * sample_period_s_;
  int slowest = 0;
  for (int a = 0; a < kAxles; ++a) {
    acceleration_[a] = span > 0 ? (v[a] - oldest[a]) / window : 0.0;
    if (v[a] < v[slowest]) slowest = a;
  }
  const double denominator = std::max(std::fabs(ground_estimate_m_s), speed_floor_m_s);
  for (int a = 0; a < kAxles; ++a) {
    const double speed_term = (v[a] - ground_estimate_m_s) / denominator;
    const double excess = std::max(0.0, acceleration_[a] - acceleration_[slowest] - threshold_m_s2_);
    signal_[a] = speed_term + excess * window / denominator;
  }
  return signal_;
}

}  // namespace locosim
