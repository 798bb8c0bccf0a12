// locosim — the track-following frame at one position along a designed track.
// Owns: what a query at chainage s returns for the bodies that ride on the track: the
// centreline point (midway between the rails' nominal contact points, at top of rail) in the
// fixed ground frame (x east/forward at s = 0, y left, z up), the rotation whose columns are the
// track's tangent t, lateral l (in the plane of the rails, to the left) and normal n (up, out of
// the plane of the rails) in ground coordinates, and the frame's rates per metre of chainage.
// R = Rz(ψ)·Ry(−β)·Rx(−φ): heading ψ, gradient angle β = atan(dz/ds), cant angle φ (> 0 banks the
// track towards +y, i.e. rolls it by −φ about its tangent).
#pragma once

#include <Eigen/Core>

namespace locosim {

/// Default-constructed: the frame of straight, level track along ground x at the origin.
struct TrackFrame {
  double s_m = 0.0;                     ///< plan chainage of the query [m]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centreline point in the ground frame [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns t, l, n in ground coordinates
  double curvature_per_m = 0.0;         ///< plan curvature κ = dψ/ds [1/m], > 0 to the left
  double heading_rad = 0.0;             ///< ψ [rad], 0 along ground x at s = 0
  double gradient = 0.0;                ///< dz/ds [1]
  double cant_m = 0.0;                  ///< signed cant h [m]
  double cant_angle_rad = 0.0;          ///< φ = asin(h / contact spacing) [rad]
  /// Angular velocity of the frame per metre of chainage, in ground coordinates [rad/m]:
  /// κ·e_z − β'·l0 − φ'·t (l0 the horizontal left unit vector); multiply by ds/dt for ω.
  Eigen::Vector3d angular_rate_per_m = Eigen::Vector3d::Zero();
  /// dr/ds, the centreline's rate per metre of chainage (= t·sqrt(1 + gradient²)) [1].
  Eigen::Vector3d position_rate = Eigen::Vector3d::UnitX();

  Eigen::Vector3d tangent() const { return rotation.col(0); }
  Eigen::Vector3d lateral() const { return rotation.col(1); }
  Eigen::Vector3d normal() const { return rotation.col(2); }
  /// A point given in track coordinates (along t, l, n from the centreline point) in ground coordinates.
  Eigen::Vector3d toGround(const Eigen::Vector3d& local) const { return position + rotation * local; }
};

}  // namespace locosim
