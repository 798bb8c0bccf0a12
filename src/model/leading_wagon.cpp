// locosim — the leading wagon's placement on the track (see leading_wagon.h).
#include "model/leading_wagon.h"

#include <algorithm>

#include "model/track_follower.h"

namespace locosim {
namespace {

using SimTK::Vec3;

/// The track frame at chainage s, continued along the end tangent beyond the track's ends.
TrackFrame extendedFrame(const TrackDesign& track, double s) {
  const double inside = std::clamp(s, 0.0, track.length());
  TrackFrame f = track.frame(inside);
  if (s != inside) {
    f.position += (s - inside) * f.position_rate;
    f.s_m = s;
    f.angular_rate_per_m.setZero();
  }
  return f;
}

}  // namespace

LeadingWagonPose LeadingWagon::place(const TrackDesign& track, double q) const {
  LeadingWagonPose pose;
  pose.front_bogie_chainage_m = q - data_.draw_bar_length_m - data_.overhang_m;
  pose.rear_bogie_chainage_m = pose.front_bogie_chainage_m - data_.bogie_centre_spacing_m;
  const TrackFrame front = extendedFrame(track, pose.front_bogie_chainage_m);
  const TrackFrame rear = extendedFrame(track, pose.rear_bogie_chainage_m);
  pose.front_bogie_centre = toSimTK(front.position);
  pose.rear_bogie_centre = toSimTK(rear.position);
  // Body axes: x the chord; y the horizontal left normal to it rolled about x by the bogies'
  // mean cant angle (> 0 banks towards +y: the left side lower); z = x × y.
  const Vec3 chord = pose.front_bogie_centre - pose.rear_bogie_centre;
  const double chord_length = chord.norm();
  const Vec3 x = chord / chord_length;
  const Vec3 level_left = (Vec3(0, 0, 1) % x).normalize();
  const Vec3 level_up = x % level_left;
  const double cant_angle = 0.5 * (front.cant_angle_rad + rear.cant_angle_rad);
  const Vec3 y = std::cos(cant_angle) * level_left - std::sin(cant_angle) * level_up;
  const Vec3 z = x % y;
  pose.axes = SimTK::Rotation(SimTK::Mat33(x, y, z), true);
  pose.coupler_point = pose.front_bogie_centre + data_.overhang_m * x + height_ * z;
  // Rate per metre of q: the bogie centres move along the centreline at dr/ds; the chord turns
  // with their difference; the normal turns with the track frames' mean angular rate.
  const Vec3 front_rate = toSimTK(front.position_rate), rear_rate = toSimTK(rear.position_rate);
  const Vec3 chord_rate = front_rate - rear_rate;
  const Vec3 x_rate = (chord_rate - (~chord_rate * x) * x) / chord_length;
  const Vec3 turn = 0.5 * toSimTK(Eigen::Vector3d(front.angular_rate_per_m + rear.angular_rate_per_m));
  pose.coupler_point_rate = front_rate + data_.overhang_m * x_rate + height_ * (turn % z);
  return pose;
}

}  // namespace locosim
