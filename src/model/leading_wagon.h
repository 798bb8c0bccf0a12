// locosim — the leading wagon of the trailing train as a rigid body on the track (spatial model).
// Owns: the wagon's parameters (bogie centre spacing, overhang of its coupler pivot ahead of the
// front bogie centre, coupler height, the draw bar's pivot-to-pivot length) and its placement
// for a train coordinate q (the chainage of the front of the draw bar, where it meets the
// locomotive's coupler point): the two bogie centres on the track centreline at chainages
// s_f = q − draw_bar_length − overhang and s_f − bogie_centre_spacing, the body axis the chord
// from the rear to the front one (yaw and pitch from the track), rolled about it by the two
// bogies' mean cant angle, and the front coupler pivot at the overhang
// ahead of the front bogie centre along that axis and at the coupler height along its normal;
// with the pivot's rate d/dq for the coupler's damping. Beyond the track's ends the centreline
// is continued along the end tangent.
// Frame: Ground, x east/forward at chainage 0, y left, z up; SI units.
#pragma once

#include <Simbody.h>

#include "track/track_design.h"
#include "vehicle/leading_wagon_data.h"

namespace locosim {

/// The wagon's place for one train coordinate, in ground coordinates.
struct LeadingWagonPose {
  double front_bogie_chainage_m = 0.0, rear_bogie_chainage_m = 0.0;
  SimTK::Vec3 front_bogie_centre, rear_bogie_centre;
  SimTK::Rotation axes;          ///< columns: body x (rear → front chord), y (left), z (up)
  SimTK::Vec3 coupler_point;     ///< the front coupler pivot
  SimTK::Vec3 coupler_point_rate;  ///< d(coupler_point)/dq [1]
};

class LeadingWagon {
 public:
  LeadingWagon(const LeadingWagonData& data, double coupler_height_m) : data_(data), height_(coupler_height_m) {}

  LeadingWagonPose place(const TrackDesign& track, double train_coordinate_m) const;
  const LeadingWagonData& data() const { return data_; }
  double couplerHeight_m() const { return height_; }

 private:
  LeadingWagonData data_;
  double height_;
};

}  // namespace locosim
