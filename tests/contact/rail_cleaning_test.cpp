// Tests of rail cleaning and sanding (contact/rail_cleaning.h) against the model's limits
// written out by hand: one wheel ahead, wheels that recover nothing (L → ∞), the direction of
// travel, the sand's decay behind the leading wheel, and the blend's end points and continuity.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/friction_library.h"
#include "contact/rail_cleaning.h"

namespace locosim {
namespace {

TEST(RailCleaning, OneWheelAheadCleansByEfficiencyTimesItsRecovery) {
  // Wheel 0 at 10 m runs 4 m ahead of wheel 1: c_1 = η·e^(−4/L), c_0 = 0.
  const std::vector<double> c = railCleaningLevels({10.0, 6.0}, +1.0, 0.3, 20.0);
  EXPECT_DOUBLE_EQ(c[0], 0.0);
  EXPECT_NEAR(c[1], 0.3 * std::exp(-0.2), 1e-15);
}

TEST(RailCleaning, WithoutRecoveryEachWheelRemovesItsShareOfWhatIsLeft) {
  // L → ∞: behind n wheels (1 − η)^n of the contamination is left.
  const std::vector<double> c = railCleaningLevels({3.0, 2.0, 1.0, 0.0}, +1.0, 0.25, 1e12);
  for (int n = 0; n < 4; ++n) EXPECT_NEAR(c[n], 1.0 - std::pow(0.75, n), 1e-9) << n;
}

TEST(RailCleaning, RunningBackwardsTheLastWheelLeads) {
  const std::vector<double> forward = railCleaningLevels({5.0, 3.0, 0.0}, +1.0, 0.4, 10.0);
  const std::vector<double> backward = railCleaningLevels({-5.0, -3.0, 0.0}, -1.0, 0.4, 10.0);  // mirrored
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(forward[k], backward[k], 1e-15);
  EXPECT_DOUBLE_EQ(railCleaningLevels({5.0, 0.0}, -1.0, 0.4, 10.0)[1], 0.0);
}

TEST(RailCleaning, ZeroEfficiencyCleansNothingAndFullEfficiencyWithoutRecoveryCleansAll) {
  for (double c : railCleaningLevels({2.0, 1.0, 0.0}, +1.0, 0.0, 5.0)) EXPECT_EQ(c, 0.0);
  const std::vector<double> full = railCleaningLevels({2.0, 1.0, 0.0}, +1.0, 1.0, 1e12);
  EXPECT_NEAR(full[1], 1.0, 1e-9);
  EXPECT_NEAR(full[2], 1.0, 1e-9);
}

TEST(Sanding, LeadingWheelSeesTheLaidLevelAndTheOthersItsDecay) {
  const std::vector<double> s = sandLevels({8.65, 6.75, -8.65}, +1.0, 0.8, 15.0);
  EXPECT_DOUBLE_EQ(s[0], 0.8);
  EXPECT_NEAR(s[1], 0.8 * std::exp(-1.9 / 15.0), 1e-15);
  EXPECT_NEAR(s[2], 0.8 * std::exp(-17.3 / 15.0), 1e-14);
  const std::vector<double> back = sandLevels({8.65, 6.75, -8.65}, -1.0, 0.8, 15.0);
  EXPECT_DOUBLE_EQ(back[2], 0.8);
}

TEST(RailCleaning, BlendHitsBothConditionsAtItsEndsAndIsContinuous) {
  const FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  const PolachFriction dry = library.get(library.find("dry")).parameters, wet = library.get(library.find("wet")).parameters;
  const PolachFriction at0 = blendFriction(wet, dry, 0.0), at1 = blendFriction(wet, dry, 1.0);
  EXPECT_EQ(at0.mu_static, wet.mu_static);
  EXPECT_EQ(at0.reduction_kS, wet.reduction_kS);
  EXPECT_DOUBLE_EQ(at1.mu_static, dry.mu_static);
  EXPECT_DOUBLE_EQ(at1.decay_B_s_per_m, dry.decay_B_s_per_m);
  const PolachFriction half = blendFriction(wet, dry, 0.5);
  EXPECT_NEAR(half.mu_static, 0.385, 1e-15);  // (0.30 + 0.47)/2
  EXPECT_NEAR(half.ratio_A, 0.41, 1e-15);     // (0.38 + 0.44)/2
  // Continuity: a small change of the level changes the friction little.
  const double w = 0.37;
  EXPECT_NEAR(polachFrictionCoefficient(blendFriction(wet, dry, w + 1e-9), 1.0),
              polachFrictionCoefficient(blendFriction(wet, dry, w), 1.0), 1e-9);
}

TEST(Sanding, SandNeverLowersTheFriction) {
  const FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  const PolachFriction dry = library.get(library.find("dry")).parameters;
  const PolachFriction sanded_dry = raiseFriction(dry, kSandedRail, 1.0);
  EXPECT_EQ(sanded_dry.mu_static, 0.47);            // the sanded 0.40 is below dry: kept
  EXPECT_DOUBLE_EQ(sanded_dry.decay_B_s_per_m, 0.3);  // less decay with slip: raised friction
  for (double w : {0.0, 0.5, 1.0, 2.0, 5.0})
    EXPECT_GE(polachFrictionCoefficient(sanded_dry, w), polachFrictionCoefficient(dry, w) - 1e-15) << w;
}

TEST(RailSurfaceConditions, SandingOnlyInsideItsTimeWindowAndCleaningBeforeSand) {
  FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  const int sanded = library.define("sanded", kSandedRail);
  std::vector<PolachFriction> friction;
  for (int i = 0; i < library.size(); ++i) friction.push_back(library.get(i).parameters);
  RailCleaningSettings settings;
  settings.enabled = true;
  settings.efficiency = 0.5;
  settings.recovery_length_m = 1e12;
  settings.limit_condition = library.find("dry");
  settings.sanding.enabled = true;
  settings.sanding.from_s = 1.0;
  settings.sanding.until_s = 2.0;
  settings.sanding.level_at_leading_axle = 0.5;
  settings.sanding.recovery_length_m = 1e12;
  settings.sanding.condition = sanded;
  RailSurfaceConditions surface(settings, friction, 2);
  const int wet = library.find("wet");
  surface.update(0.5, {1.0, 0.0}, 10.0);
  EXPECT_EQ(surface.sandLevel(0), 0.0);
  EXPECT_NEAR(surface.friction(1, wet).mu_static, 0.5 * 0.30 + 0.5 * 0.47, 1e-12);
  surface.update(1.5, {1.0, 0.0}, 10.0);
  // Wheel 1: half cleaned towards dry (0.385), then half sanded towards 0.40.
  EXPECT_NEAR(surface.friction(1, wet).mu_static, 0.5 * 0.385 + 0.5 * 0.40, 1e-12);
  EXPECT_NEAR(surface.friction(0, wet).mu_static, 0.5 * 0.30 + 0.5 * 0.40, 1e-12);
  surface.update(2.0, {1.0, 0.0}, 0.0);  // at rest: the last direction holds; sander off
  EXPECT_EQ(surface.sandLevel(0), 0.0);
  EXPECT_NEAR(surface.cleaningLevel(1), 0.5, 1e-12);
}

}  // namespace
}  // namespace locosim
