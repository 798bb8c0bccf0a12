// locosim — where a point of the vehicle is along a designed track.
// Owns: the chainage s at which a point in the ground frame lies in the track's normal plane
// (its foot on the centreline), found by Newton's method from the last answer (a point moves a
// few millimetres per step, so two iterations converge to 1e-9 m), and the track frame there.
// One follower per point that is tracked (each wheelset, each body, the coupler).
// Ground frame: x east/forward at s = 0, y left, z up (track/track_frame.h).
#pragma once

#include <Simbody.h>

#include <algorithm>

#include "track/track_design.h"

namespace locosim {

class TrackFollower {
 public:
  TrackFollower() = default;
  TrackFollower(const TrackDesign& track, double start_chainage_m)
      : track_(&track), s_(start_chainage_m), frame_(track.frame(std::clamp(start_chainage_m, 0.0, track.length()))) {}

  /// The track frame at the foot of `point`; throws SimulationError when the point has left
  /// the track's ends.
  const TrackFrame& follow(const SimTK::Vec3& point);

  double chainage_m() const { return s_; }
  const TrackFrame& frame() const { return frame_; }

 private:
  const TrackDesign* track_ = nullptr;
  double s_ = 0.0;
  TrackFrame frame_{};
};

/// Conversions between Simbody and Eigen vectors and rotations.
inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }
inline SimTK::Rotation toSimTK(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return SimTK::Rotation(m, true);
}

}  // namespace locosim
