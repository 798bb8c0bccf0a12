// locosim — where and when each friction condition applies.
// Owns: a piecewise-constant schedule of friction conditions, keyed either on simulated time
// [s] (Case 1: dry–wet–dry) or on position along the track [m] (a wet section). Each query
// gives both time and the wheel's own position, so every wheel of a locomotive can see its
// own condition (a wet patch reaches axle 1 before axle 6).
#pragma once

#include <vector>

namespace locosim {

class FrictionSchedule {
 public:
  enum class Axis { Time, Position };

  struct Segment {
    double from = 0.0;   ///< start of the segment [s] or [m], depending on the axis
    int condition = 0;   ///< index into the FrictionLibrary
  };

  FrictionSchedule() = default;
  /// `segments` must be non-empty with strictly increasing `from`; before the first segment
  /// the first condition applies. Throws std::invalid_argument otherwise.
  FrictionSchedule(Axis axis, std::vector<Segment> segments);

  /// The condition index in force at time `time_s` for a wheel at `position_m`.
  int conditionAt(double time_s, double position_m) const {
    const double key = axis_ == Axis::Time ? time_s : position_m;
    // Schedules are short (a handful of segments): a linear scan from the end is fastest.
    for (int i = static_cast<int>(segments_.size()) - 1; i > 0; --i)
      if (key >= segments_[i].from) return segments_[i].condition;
    return segments_.front().condition;
  }

  Axis axis() const { return axis_; }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  Axis axis_ = Axis::Time;
  std::vector<Segment> segments_{Segment{}};
};

}  // namespace locosim
