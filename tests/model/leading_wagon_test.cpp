// Tests of the leading wagon's placement on the track against the geometry of a rigid body whose
// two bogie centres ride on the centreline: on a circle of radius R (plan) the bogie centres on
// the circle, the body axis their chord, the coupler pivot at the overhang a beyond the front one
// outward of the centreline by sqrt(R² − (c/2)² + (c/2 + a)²) − R ≈ ((L/2 + a)² − (L/2)²)/(2R);
// in a sag vertical curve the same in the vertical plane; on canted track rolled by the cant
// angle; on straight level track the pivot the draw bar's length behind the train coordinate at
// the coupler height; the pivot's rate against a central difference of its position.
#include <gtest/gtest.h>

#include <cmath>

#include "model/leading_wagon.h"
#include "track/track_design.h"

namespace locosim {
namespace {

using SimTK::Vec3;

std::shared_ptr<const TrackDesign> circleTrack(double radius_m, double cant_m) {
  TrackDesignParameters p;
  p.segments = {TrackSegment::circularCurve(400.0, 1.0 / radius_m, cant_m)};
  return std::make_shared<const TrackDesign>(p);
}

TEST(LeadingWagon, OnStraightLevelTrackThePivotIsTheDrawBarBehindTheTrainCoordinate) {
  TrackDesignParameters p;
  p.segments = {TrackSegment::tangent(300.0)};
  const TrackDesign track(p);
  const LeadingWagon wagon(LeadingWagonData{}, 0.875);
  const LeadingWagonPose pose = wagon.place(track, 100.0);
  EXPECT_NEAR(pose.coupler_point[0], 100.0 - 1.7, 1e-12);
  EXPECT_EQ(pose.coupler_point[1], 0.0);
  EXPECT_NEAR(pose.coupler_point[2], 0.875, 1e-15);
  EXPECT_NEAR(pose.coupler_point_rate[0], 1.0, 1e-15);
  EXPECT_EQ(pose.coupler_point_rate[1], 0.0);
  EXPECT_EQ(pose.coupler_point_rate[2], 0.0);
  // Behind the track's start the centreline goes on along its first tangent.
  const LeadingWagonPose before = wagon.place(track, 5.0);
  EXPECT_NEAR(before.rear_bogie_centre[0], 5.0 - 1.7 - 2.0 - 10.0, 1e-12);
  EXPECT_NEAR(before.coupler_point[0], 5.0 - 1.7, 1e-12);
}

TEST(LeadingWagon, OnACircleTheCouplerPivotLiesOutsideByTheOverhangsGeometry) {
  const double R = 300.0, L = 10.0, a = 2.0, h = 0.875;
  const LeadingWagon wagon(LeadingWagonData{L, a, h, 1.7}, h);
  const std::shared_ptr<const TrackDesign> track = circleTrack(R, 0.0);
  const Vec3 centre(0.0, R, 0.0);  // the circle from the origin along +x, turning left
  const LeadingWagonPose pose = wagon.place(*track, 150.0);
  // Bogie centres on the circle.
  EXPECT_NEAR((pose.front_bogie_centre - centre).norm(), R, 1e-9);
  EXPECT_NEAR((pose.rear_bogie_centre - centre).norm(), R, 1e-9);
  // The axis is the chord: normal to the radius through its midpoint, horizontal.
  const Vec3 mid = 0.5 * (pose.front_bogie_centre + pose.rear_bogie_centre);
  EXPECT_NEAR(~pose.axes.x().asVec3() * (mid - centre), 0.0, 1e-9);
  EXPECT_NEAR(pose.axes.x()[2], 0.0, 1e-12);
  EXPECT_NEAR(pose.axes.z()[2], 1.0, 1e-12);
  // The pivot's distance from the centre, exact for a chord c, and the offset's approximation.
  const double c = (pose.front_bogie_centre - pose.rear_bogie_centre).norm();
  const Vec3 plan(pose.coupler_point[0], pose.coupler_point[1], 0.0);
  const double offset = (plan - centre).norm() - R;
  EXPECT_NEAR(offset, std::sqrt(R * R - c * c / 4.0 + (c / 2.0 + a) * (c / 2.0 + a)) - R, 1e-9);
  const double approx = ((L / 2 + a) * (L / 2 + a) - (L / 2) * (L / 2)) / (2.0 * R);
  EXPECT_NEAR(offset, approx, 1e-3 * approx);
  std::printf("[wagon on R = %.0f m] pivot %.2f mm outside the centreline (approximation %.2f mm)\n", R, 1e3 * offset,
              1e3 * approx);
  EXPECT_NEAR(pose.coupler_point[2], h, 1e-12);
}

TEST(LeadingWagon, InACantedCircleTheBodyRollsByTheCantAngle) {
  const double R = 300.0, cant = 0.15;
  const LeadingWagon wagon(LeadingWagonData{}, 0.875);
  const std::shared_ptr<const TrackDesign> track = circleTrack(R, cant);
  const LeadingWagonPose pose = wagon.place(*track, 150.0);
  const double phi = std::asin(cant / track->parameters().contact_spacing_m);
  // Cant > 0 banks the track towards +y (the inside of this left curve): the left side lower.
  EXPECT_NEAR(pose.axes.y()[2], -std::sin(phi), 1e-9);
  EXPECT_NEAR(pose.axes.x()[2], 0.0, 1e-12);
  // The pivot at the coupler height along the tilted normal: h·cos φ above the rails' plane level.
  const double z_rails = 0.5 * (pose.front_bogie_centre[2] + pose.rear_bogie_centre[2]);
  EXPECT_NEAR(pose.coupler_point[2] - z_rails, 0.875 * std::cos(phi), 1e-9);
}

TEST(LeadingWagon, InASagTheAxisPitchesWithTheChordAndThePivotLiesBelowTheRails) {
  // Level, then a vertical curve of radius Rv from 0 to +3 % centred at 200 m, then the grade.
  const double Rv = 2000.0, g = 0.03, L = 10.0, a = 2.0, h = 0.875;
  TrackDesignParameters p;
  p.segments = {TrackSegment::tangent(500.0)};
  p.profile = VerticalProfile(0.0, {GradientChange{0.0, 0.0, 0.0}, GradientChange{200.0, g, Rv}});
  const TrackDesign track(p);
  const LeadingWagon wagon(LeadingWagonData{L, a, h, 1.7}, h);
  // Every point in the curve (170 … 230 m): z = (s − 170)²/(2 Rv).
  const auto z = [&](double s) { return (s - 170.0) * (s - 170.0) / (2.0 * Rv); };
  const LeadingWagonPose pose = wagon.place(track, 215.0);
  const double sf = pose.front_bogie_chainage_m, sr = pose.rear_bogie_chainage_m;
  ASSERT_GT(sr, 170.0);
  ASSERT_LT(sf + a, 230.0);
  EXPECT_NEAR(pose.front_bogie_centre[2], z(sf), 1e-9);
  // The chord's slope is the gradient at its midpoint.
  const double slope = ((sf + sr) / 2.0 - 170.0) / Rv;
  EXPECT_NEAR(pose.axes.x()[2] / std::hypot(pose.axes.x()[0], pose.axes.x()[1]), slope, 1e-9);
  // Below the pivot by h along the body's normal the point on the chord's extension, which lies
  // below the parabola by (s − s_r)(s − s_f)/(2 Rv) ≈ ((L/2 + a)² − (L/2)²)/(2 Rv).
  const Vec3 x = pose.axes.x().asVec3();
  const Vec3 foot = pose.coupler_point - h * Vec3(-x[2], 0.0, x[0]);
  const double below = z(foot[0]) - foot[2];
  EXPECT_NEAR(below, (foot[0] - sr) * (foot[0] - sf) / (2.0 * Rv), 1e-9);
  const double approx = ((L / 2 + a) * (L / 2 + a) - (L / 2) * (L / 2)) / (2.0 * Rv);
  EXPECT_NEAR(below, approx, 1e-3 * approx);
  // After the curve, on the grade: pitched up by atan(g).
  const LeadingWagonPose graded = wagon.place(track, 300.0);
  EXPECT_NEAR(std::atan2(graded.axes.x()[2], graded.axes.x()[0]), std::atan(g), 1e-9);
}

TEST(LeadingWagon, ThePivotsRateIsTheDerivativeOfItsPosition) {
  TrackDesignParameters p;
  p.segments = {TrackSegment::tangent(50.0), TrackSegment::clothoid(60.0, 0.0, 1.0 / 300.0, 0.1),
                TrackSegment::circularCurve(200.0, 1.0 / 300.0, 0.1)};
  p.profile = VerticalProfile(0.0, {GradientChange{0.0, 0.0, 0.0}, GradientChange{100.0, 0.02, 2000.0}});
  const TrackDesign track(p);
  const LeadingWagon wagon(LeadingWagonData{}, 0.875);
  for (double q : {30.0, 70.0, 95.0, 110.0, 180.0}) {
    const double d = 1e-4;
    const Vec3 numeric = (wagon.place(track, q + d).coupler_point - wagon.place(track, q - d).coupler_point) / (2 * d);
    const Vec3 rate = wagon.place(track, q).coupler_point_rate;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rate[k], numeric[k], 2e-5) << "q = " << q << ", component " << k;
  }
}

}  // namespace
}  // namespace locosim
