// Tests of the friction-condition library and of the time/position schedule.
#include <gtest/gtest.h>

#include <stdexcept>

#include "contact/friction_library.h"
#include "contact/friction_schedule.h"
#include "contact/polach.h"

namespace locosim {
namespace {

TEST(FrictionLibrary, ReferenceConditionsBehaveAsDryAndWetRail) {
  // What the two built-in conditions must mean, whatever their numbers: named dry and wet;
  // the friction law (6.14) starts at μ_s at zero slip velocity and falls monotonically
  // towards A·μ_s; wet rail gives less friction than dry over the slip velocities of creep
  // control (up to 2 m/s: creep 0.35 at 20 km/h, 0.09 at 80 km/h), and a lower creep-force curve
  // at every creep up to there (20 km/h, SPEC wheel load). (The reconstructed Table 6.2 puts wet
  // above dry between 2.2 and 6.7 m/s of slip velocity, in heavy wheelspin: docs/config.md.)
  const FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  ASSERT_EQ(library.size(), 2);
  EXPECT_EQ(library.namesList(), "dry, wet");
  EXPECT_EQ(library.find("icy"), -1);
  const PolachFriction& dry = library.get(library.find("dry")).parameters;
  const PolachFriction& wet = library.get(library.find("wet")).parameters;
  for (const PolachFriction* f : {&dry, &wet}) {
    EXPECT_DOUBLE_EQ(polachFrictionCoefficient(*f, 0.0), f->mu_static);
    EXPECT_NEAR(polachFrictionCoefficient(*f, 1e4), f->ratio_A * f->mu_static, 1e-12);
    double previous = polachFrictionCoefficient(*f, 0.0);
    for (double w = 0.1; w < 50.0; w += 0.1) {
      const double mu = polachFrictionCoefficient(*f, w);
      EXPECT_LE(mu, previous);
      previous = mu;
    }
  }
  const ContactPatch patch{0.0052, 0.0164, 8.4e10, 4.1};
  for (double w = 0.0; w <= 2.0; w += 0.05) EXPECT_LT(polachFrictionCoefficient(wet, w), polachFrictionCoefficient(dry, w));
  for (double s = 1e-4; s < 0.35; s *= 1.3)
    EXPECT_LT(polachCreepForce(109545.0, s, s * 5.56, patch, wet), polachCreepForce(109545.0, s, s * 5.56, patch, dry));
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
