// locosim — where a point of the vehicle is along a designed track (see track_follower.h).
#include "model/track_follower.h"

#include <cmath>
#include <string>

#include "core/creep_step_guard.h"
#include "core/errors.h"

namespace locosim {

const TrackFrame& TrackFollower::follow(const SimTK::Vec3& point) {
  const Eigen::Vector3d p(point[0], point[1], point[2]);
  for (int iteration = 0; iteration < 8; ++iteration) {
    if (!(s_ >= 0.0 && s_ <= track_->length()))
      throw SimulationError("the vehicle has left the designed track (chainage " + messageNumber(s_) +
                            " m outside 0 … " + messageNumber(track_->length()) + " m)");
    // The frame at the chainage of the last answer is still the one held (a pure function of s).
    if (iteration > 0 || frame_.s_m != s_) frame_ = track_->frame(s_);
    // Foot of the point: (p − c(s))·t = 0. d/ds of it = −|c'| + (p − c)·t' with t' = κ·l (plan).
    const Eigen::Vector3d d = p - frame_.position;
    const double residual = d.dot(frame_.tangent());
    const double slope = frame_.position_rate.norm() - frame_.curvature_per_m * d.dot(frame_.lateral());
    const double step = residual / slope;
    s_ = std::clamp(s_ + step, 0.0, track_->length());
    if (std::fabs(step) < 1e-9) break;
  }
  frame_ = track_->frame(s_);
  return frame_;
}

}  // namespace locosim
