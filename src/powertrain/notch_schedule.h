// locosim — driver's notch (throttle) position over time.
// Owns: a piecewise-linear notch schedule N(t) ∈ [0, 8] given as (time [s], notch) points;
// linear between points, held before the first and after the last. "Idle → 8 over the first
// 2 s" is the two points (0, 0) and (2, 8). Notch values between integers are allowed: (6.4)
// and (6.5) are continuous in N.
#pragma once

#include <vector>

namespace locosim {

class NotchSchedule {
 public:
  struct Point {
    double time_s = 0.0;
    double notch = 0.0;
  };

  static constexpr double kMaxNotch = 8.0;

  NotchSchedule() = default;
  /// Points must be non-empty, with strictly increasing times and notches in [0, 8];
  /// otherwise std::invalid_argument.
  explicit NotchSchedule(std::vector<Point> points);

  double notchAt(double time_s) const;
  const std::vector<Point>& points() const { return points_; }

 private:
  std::vector<Point> points_{Point{}};
};

}  // namespace locosim
