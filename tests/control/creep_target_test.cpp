// Tests of the creep-target rules of the reference studies.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/adhesion_limit.h"
#include "contact/friction_library.h"
#include "control/creep_target.h"
#include "support/polach_reference.h"

namespace locosim {
namespace {

TEST(CreepTarget, ConstantAndPerCondition) {
  CreepTarget constant = CreepTarget::constant(0.1);
  EXPECT_EQ(constant.at(3.0, 0), 0.1);
  CreepTarget by_condition = CreepTarget::perCondition({0.07, 0.15});
  EXPECT_EQ(by_condition.at(5.56, 0), 0.07);
  EXPECT_EQ(by_condition.at(5.56, 1), 0.15);
}

TEST(CreepTarget, SpeedDependentOptimumFollowsFig626) {
  const ContactPatch patch{0.0052, 0.0164, 8.4e10, 4.1};
  const PolachFriction wet = FrictionLibrary::withReferenceConditions().get(1).parameters;
  CreepTarget target = CreepTarget::speedDependentOptimum(0.1, 45.0 / 3.6, 0.01, 1.0, 109545.0, patch, wet);
  EXPECT_EQ(target.at(10.0 / 3.6, 1), 0.1);
  EXPECT_EQ(target.at(45.0 / 3.6, 1), 0.1);
  for (double kmh : {50.0, 60.0, 70.0}) {
    const double v = kmh / 3.6;
    // Independent: scan the grid {0.01, …, 1} with the paper's formula at the speed rounded to
    // 0.05 m/s (the rule's documented resolution); ties go to the smaller creep.
    const double rounded = std::round(v / 0.05) * 0.05;
    double expected = 0.0, best = -1.0;
    for (int k = 1; k <= 100; ++k) {
      const double s = 0.01 * k, F = test::polachReferenceForce(test::specWet(), 109545.0, s, s * rounded);
      if (F > best) { best = F; expected = s; }
    }
    EXPECT_NEAR(target.at(v, 1), expected, 1e-12) << kmh;
    EXPECT_GT(target.at(v, 1), 0.0);
    EXPECT_LE(target.at(v, 1), 0.1);
  }
}

}  // namespace
}  // namespace locosim
