// Tests of the friction-condition library and of the time/position schedule.
#include <gtest/gtest.h>

#include <stdexcept>

#include "contact/friction_library.h"
#include "contact/friction_schedule.h"

namespace locosim {
namespace {

TEST(FrictionLibrary, ReferenceConditionsMatchSpecTable) {
  const FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  ASSERT_EQ(library.size(), 2);
  const PolachFriction& dry = library.get(library.find("dry")).parameters;
  const PolachFriction& wet = library.get(library.find("wet")).parameters;
  EXPECT_DOUBLE_EQ(dry.mu_static, 0.47);
  EXPECT_DOUBLE_EQ(dry.ratio_A, 0.44);
  EXPECT_DOUBLE_EQ(dry.decay_B_s_per_m, 0.7);
  EXPECT_DOUBLE_EQ(dry.reduction_kA, 0.6);
  EXPECT_DOUBLE_EQ(dry.reduction_kS, 0.15);
  EXPECT_DOUBLE_EQ(wet.mu_static, 0.30);
  EXPECT_DOUBLE_EQ(wet.ratio_A, 0.38);
  EXPECT_DOUBLE_EQ(wet.decay_B_s_per_m, 0.1);
  EXPECT_DOUBLE_EQ(wet.reduction_kA, 0.29);
  EXPECT_DOUBLE_EQ(wet.reduction_kS, 0.09);
  EXPECT_EQ(library.find("icy"), -1);
  EXPECT_EQ(library.namesList(), "dry, wet");
}

TEST(FrictionLibrary, ConfigDefinedConditionsAddOrReplace) {
  FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  const int leaves = library.define("leaves", PolachFriction{0.1, 0.4, 0.2, 0.2, 0.05});
  EXPECT_EQ(leaves, 2);
  EXPECT_EQ(library.define("dry", PolachFriction{0.5, 0.4, 0.6, 0.6, 0.15}), 0);
  EXPECT_DOUBLE_EQ(library.get(0).parameters.mu_static, 0.5);
  EXPECT_EQ(library.size(), 3);
}

TEST(FrictionSchedule, TimeScheduleSwitchesAtBoundaries) {
  const FrictionSchedule schedule(FrictionSchedule::Axis::Time, {{0.0, 0}, {6.0, 1}, {8.0, 0}});
  EXPECT_EQ(schedule.conditionAt(0.0, 1e9), 0);
  EXPECT_EQ(schedule.conditionAt(5.999, 0.0), 0);
  EXPECT_EQ(schedule.conditionAt(6.0, 0.0), 1);
  EXPECT_EQ(schedule.conditionAt(7.999, 0.0), 1);
  EXPECT_EQ(schedule.conditionAt(8.0, 0.0), 0);
  EXPECT_EQ(schedule.conditionAt(-1.0, 0.0), 0);  // before the first segment: the first condition
}

TEST(FrictionSchedule, PositionScheduleIgnoresTime) {
  const FrictionSchedule schedule(FrictionSchedule::Axis::Position, {{0.0, 0}, {100.0, 1}, {150.0, 0}});
  EXPECT_EQ(schedule.conditionAt(1000.0, 99.0), 0);
  EXPECT_EQ(schedule.conditionAt(0.0, 120.0), 1);
  EXPECT_EQ(schedule.conditionAt(0.0, 150.0), 0);
}

TEST(FrictionSchedule, RejectsEmptyOrUnorderedSegments) {
  EXPECT_THROW(FrictionSchedule(FrictionSchedule::Axis::Time, {}), std::invalid_argument);
  EXPECT_THROW(FrictionSchedule(FrictionSchedule::Axis::Time, {{0.0, 0}, {0.0, 1}}), std::invalid_argument);
  EXPECT_THROW(FrictionSchedule(FrictionSchedule::Axis::Time, {{5.0, 0}, {1.0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace locosim
