// locosim — friction schedule (see friction_schedule.h).
#include "contact/friction_schedule.h"

#include <stdexcept>
#include <string>

namespace locosim {

FrictionSchedule::FrictionSchedule(Axis axis, std::vector<Segment> segments)
    : axis_(axis), segments_(std::move(segments)) {
  if (segments_.empty()) throw std::invalid_argument("a friction schedule needs at least one segment");
  for (std::size_t i = 1; i < segments_.size(); ++i)
    if (!(segments_[i].from > segments_[i - 1].from))
      throw std::invalid_argument("friction schedule segment " + std::to_string(i + 1) +
                                  " must start after segment " + std::to_string(i));
}

}  // namespace locosim
