// locosim — notch schedule (see notch_schedule.h).
#include "powertrain/notch_schedule.h"

#include <stdexcept>
#include <string>

namespace locosim {

NotchSchedule::NotchSchedule(std::vector<Point> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("a notch schedule needs at least one point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!(points_[i].notch >= 0.0 && points_[i].notch <= kMaxNotch))
      throw std::invalid_argument("notch " + std::to_string(points_[i].notch) + " of point " +
                                  std::to_string(i + 1) + " is outside 0…8");
    if (i > 0 && !(points_[i].time_s > points_[i - 1].time_s))
      throw std::invalid_argument("notch schedule point " + std::to_string(i + 1) +
                                  " must come after point " + std::to_string(i));
  }
}

double NotchSchedule::notchAt(double time_s) const {
  if (time_s <= points_.front().time_s) return points_.front().notch;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (time_s < points_[i].time_s) {
      const Point& a = points_[i - 1];
      const Point& b = points_[i];
      return a.notch + (b.notch - a.notch) * (time_s - a.time_s) / (b.time_s - a.time_s);
    }
  }
  return points_.back().notch;
}

}  // namespace locosim
