// Tests of the run-time contact table against independent references: its nodes against
// ContactGeometry::solve started cold (no warm start) at the same y; its points' Hertz data
// against hertzContact at another load (N ∝ δ^1.5, a and b ∝ N^(1/3)); between nodes against
// solve where the geometry is smooth; the mirror symmetry of the S1002/60E1 pair; the range
// and the input checks. Also records the build time.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "contact/wheelset_contact_table.h"
#include "core/errors.h"

namespace locosim {
namespace {

const std::string kDir = std::string(LOCOSIM_SOURCE_DIR) + "/models/profiles/";

const ContactGeometry& s1002OnUic60() {
  static const ContactGeometry geometry(WheelRailProfile::fromCsv(kDir + "s1002_wheel.csv"),
                                        WheelRailProfile::fromCsv(kDir + "uic60_rail.csv"),
                                        WheelsetTrackGeometry{});
  return geometry;
}

const WheelsetContactTable& defaultTable() {
  static const WheelsetContactTable table(s1002OnUic60());
  return table;
}

TEST(WheelsetContactTable, DefaultRangeAndStepAndBuildTime) {
  const WheelsetContactTable& table = defaultTable();
  EXPECT_DOUBLE_EQ(table.halfRange_m(), 0.015);
  ASSERT_EQ(table.entries().size(), 601u);
  EXPECT_NEAR(table.entries().front().lateral_displacement_m, -0.015, 1e-15);
  EXPECT_NEAR(table.entries().back().lateral_displacement_m, 0.015, 1e-15);
  std::cout << "contact table build time: " << table.buildTime_s() << " s for "
            << table.entries().size() << " entries\n";
  RecordProperty("build_time_s", std::to_string(table.buildTime_s()));
}

void expectSamePoint(const ContactPoint& p, const TableContactPoint& q, int side, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(p.present, q.present);
  if (!p.present) return;
  EXPECT_NEAR(q.track_y_m, p.track_y_m, 1e-10);
  EXPECT_NEAR(q.track_z_m, p.track_z_m, 1e-10);
  EXPECT_NEAR(q.rolling_radius_m, p.rolling_radius_m, 1e-10);
  EXPECT_NEAR(q.contact_angle_rad, p.contact_angle_rad, 1e-9);
  EXPECT_NEAR(q.gap_m, p.gap_m, 1e-10);
  EXPECT_NEAR(q.wheel_profile_y_m, p.wheel_profile_y_m, 1e-9);
  EXPECT_NEAR(q.rail_profile_y_m, p.rail_profile_y_m, 1e-9);
  // The axle offset is the taping line's ±0.75 m plus the point's place on the wheel.
  EXPECT_NEAR(q.axle_offset_m, side * (0.75 + p.wheel_profile_y_m), 1e-12);
}

TEST(WheelsetContactTable, NodesEqualTheColdContactSearch) {
  const WheelsetContactTable& table = defaultTable();
  for (std::size_t i : {0u, 37u, 150u, 290u, 300u, 303u, 420u, 425u, 430u, 560u, 600u}) {
    const double y = table.entries()[i].lateral_displacement_m;
    SCOPED_TRACE("y = " + std::to_string(y * 1e3) + " mm");
    const ContactState st = s1002OnUic60().solve(y);
    TableEntry e;
    ASSERT_TRUE(table.lookup(y, e));
    EXPECT_NEAR(e.roll_rad, st.roll_rad, 1e-12);
    EXPECT_NEAR(e.axle_height_m, st.axle_height_m, 1e-11);
    EXPECT_NEAR(e.delta_r_m, st.delta_r_m, 1e-10);
    expectSamePoint(st.left.first, e.points[0][0], +1, "left first");
    expectSamePoint(st.left.second, e.points[0][1], +1, "left second");
    expectSamePoint(st.right.first, e.points[1][0], -1, "right first");
    expectSamePoint(st.right.second, e.points[1][1], -1, "right second");
  }
}

TEST(WheelsetContactTable, HertzDataScaleToAnotherLoadAsHertzSays) {
  const WheelsetContactTable& table = defaultTable();
  const double other_load = 4.0e4;  // not the reference load
  for (double y : {0.0, 0.002, -0.004, 0.0065}) {
    SCOPED_TRACE("y = " + std::to_string(y * 1e3) + " mm");
    const ContactState st = s1002OnUic60().solve(y);
    TableEntry e;
    ASSERT_TRUE(table.lookup(y, e));
    const ContactPoint& p = st.left.first;
    const HertzPatch patch = hertzContact(
        wheelRailCurvatures(p.wheel_rolling_curvature_1_per_m, p.wheel_lateral_curvature_1_per_m,
                            p.rail_lateral_curvature_1_per_m),
        other_load);
    const TableContactPoint& q = e.points[0][0];
    EXPECT_NEAR(q.hertz_constant * std::pow(patch.approach_m, 1.5), other_load, 1e-6 * other_load);
    double a = 0.0, b = 0.0;
    WheelsetContactTable::semiAxesAt(q, table.referenceLoad_N(), other_load, a, b);
    EXPECT_NEAR(a, patch.semi_axis_a_m, 1e-6 * patch.semi_axis_a_m);
    EXPECT_NEAR(b, patch.semi_axis_b_m, 1e-6 * patch.semi_axis_b_m);
    const double ratio = patch.semi_axis_a_m / patch.semi_axis_b_m;
    if (ratio >= 0.1 && ratio <= 10.0) {  // inside Kalker's table (the flange's patch is not)
      const KalkerCoefficients c = kalkerCoefficients(ratio, 0.3);
      EXPECT_NEAR(q.kalker.c11, c.c11, 1e-9);
      EXPECT_NEAR(q.kalker.c22, c.c22, 1e-9);
      EXPECT_NEAR(q.kalker.c23, c.c23, 1e-9);
    }
  }
}

TEST(WheelsetContactTable, BetweenNodesFollowsTheContactSearchWhereSmooth) {
  const WheelsetContactTable& table = defaultTable();
  for (double y : {0.0020123, -0.0031377, 0.0040011}) {
    SCOPED_TRACE("y = " + std::to_string(y * 1e3) + " mm");
    const ContactState st = s1002OnUic60().solve(y);
    TableEntry e;
    ASSERT_TRUE(table.lookup(y, e));
    EXPECT_NEAR(e.roll_rad, st.roll_rad, 1e-7);
    EXPECT_NEAR(e.delta_r_m, st.delta_r_m, 1e-6);
    EXPECT_NEAR(e.points[0][0].rolling_radius_m, st.left.first.rolling_radius_m, 1e-6);
    EXPECT_NEAR(e.points[1][0].track_y_m, st.right.first.track_y_m, 2e-5);
  }
}

TEST(WheelsetContactTable, MirrorSymmetricForTheSymmetricPair) {
  const WheelsetContactTable& table = defaultTable();
  for (double y : {0.001, 0.0035, 0.00645, 0.009}) {
    SCOPED_TRACE("y = " + std::to_string(y * 1e3) + " mm");
    TableEntry plus, minus;
    ASSERT_TRUE(table.lookup(y, plus));
    ASSERT_TRUE(table.lookup(-y, minus));
    EXPECT_NEAR(plus.roll_rad, -minus.roll_rad, 1e-10);
    EXPECT_NEAR(plus.delta_r_m, -minus.delta_r_m, 1e-9);
    EXPECT_NEAR(plus.axle_height_m, minus.axle_height_m, 1e-10);
    for (int k = 0; k < 2; ++k) {
      const TableContactPoint& l = plus.points[0][k];
      const TableContactPoint& r = minus.points[1][k];
      ASSERT_EQ(l.present, r.present);
      if (!l.present) continue;
      EXPECT_NEAR(l.axle_offset_m, -r.axle_offset_m, 1e-8);
      EXPECT_NEAR(l.track_y_m, -r.track_y_m, 1e-8);
      EXPECT_NEAR(l.rolling_radius_m, r.rolling_radius_m, 1e-9);
      EXPECT_NEAR(l.contact_angle_rad, r.contact_angle_rad, 1e-7);
      EXPECT_NEAR(l.hertz_constant, r.hertz_constant, 1e-6 * l.hertz_constant);
    }
  }
}

TEST(WheelsetContactTable, OutsideTheRangeLookupFails) {
  const WheelsetContactTable& table = defaultTable();
  TableEntry e;
  EXPECT_TRUE(table.lookup(0.015, e));
  EXPECT_TRUE(table.lookup(-0.015, e));
  EXPECT_FALSE(table.lookup(0.0151, e));
  EXPECT_FALSE(table.lookup(-0.02, e));
  EXPECT_FALSE(table.lookup(std::nan(""), e));
}

TEST(WheelsetContactTable, BadRangeStepOrLoadIsAConfigError) {
  EXPECT_THROW(WheelsetContactTable(s1002OnUic60(), 0.0), ConfigError);
  EXPECT_THROW(WheelsetContactTable(s1002OnUic60(), 0.01, -1e-4), ConfigError);
  EXPECT_THROW(WheelsetContactTable(s1002OnUic60(), 0.01, 1e-4, 0.0), ConfigError);
}

}  // namespace
}  // namespace locosim
