// Tests of the detection block and of the three traction-control configurations with fixed
// inputs: which axle is the reference, which axles a controller sees and commands.
#include <gtest/gtest.h>

#include <stdexcept>

#include "control/reference_axle_detector.h"
#include "control/traction_controller.h"

namespace locosim {
namespace {

const PiGains kGains{1.5e6, 1.0e7};
constexpr double kDt = 1e-3;

ControlInputs inputsWithCreep(const std::array<double, 6>& creep, double target = 0.07) {
  ControlInputs in;
  in.ground_speed_m_s = 10.0;
  for (int a = 0; a < 6; ++a) {
    in.wheel_speed_m_s[a] = 10.0 * (1.0 + creep[a]);
    in.creep_target[a] = target;
  }
  in.reference_torque_Nm = 46000.0;
  return in;
}

TEST(ReferenceAxleDetector, FastestMeanAndFixed) {
  const double creep[6] = {0.02, 0.09, 0.05, 0.12, 0.01, 0.03};
  const std::vector<int> all{0, 1, 2, 3, 4, 5}, front{0, 1, 2}, rear{3, 4, 5};
  const auto fastest = ReferenceAxleDetector::parse("fastest");
  EXPECT_EQ(fastest.choose(all, creep).axle, 4);
  EXPECT_DOUBLE_EQ(fastest.choose(all, creep).creep, 0.12);
  EXPECT_EQ(fastest.choose(front, creep).axle, 2);  // never sees axle 4 of the other bogie
  EXPECT_EQ(fastest.choose(rear, creep).axle, 4);
  const auto mean = ReferenceAxleDetector::parse("mean");
  EXPECT_EQ(mean.choose(front, creep).axle, 0);
  EXPECT_NEAR(mean.choose(front, creep).creep, (0.02 + 0.09 + 0.05) / 3.0, 1e-15);
  const auto fixed = ReferenceAxleDetector::parse("fixed:3");
  EXPECT_EQ(fixed.choose(all, creep).axle, 3);
  EXPECT_THROW(fixed.choose(rear, creep, 1), std::invalid_argument);  // axle 3 is not in the rear bogie
  const auto per_bogie = ReferenceAxleDetector::parse("fixed:1,6");
  EXPECT_EQ(per_bogie.choose(front, creep, 0).axle, 1);
  EXPECT_EQ(per_bogie.choose(rear, creep, 1).axle, 6);
  EXPECT_THROW(ReferenceAxleDetector::parse("fastest-ish"), std::invalid_argument);
  EXPECT_THROW(ReferenceAxleDetector::parse("fixed:"), std::invalid_argument);
  EXPECT_THROW(ReferenceAxleDetector::parse("fixed:0"), std::invalid_argument);
}

TEST(TractionController, UnknownConfigurationListsTheValidOnes) {
  try {
    makeTractionController("wheel", kGains, kDt, ReferenceAxleDetector());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown traction control configuration 'wheel'; valid are: locomotive, bogie, axle");
  }
}

TEST(TractionController, LocomotiveControlSendsOneCommandFromTheFastestAxle) {
  auto control = makeTractionController("locomotive", kGains, kDt, ReferenceAxleDetector());
  EXPECT_EQ(control->controllers(), 1);
  ControlOutputs out;
  control->update(inputsWithCreep({0.02, 0.05, 0.03, 0.10, 0.01, 0.02}), out);
  ASSERT_EQ(out.reference_axle.size(), 1u);
  EXPECT_EQ(out.reference_axle[0], 4);
  const double expected = kGains.kp_Nm * (0.07 - 0.10) + kGains.ki_Nm_per_s * (0.07 - 0.10) * kDt;
  for (int a = 0; a < 6; ++a) {
    EXPECT_NEAR(out.reduction_Nm[a], expected, 1e-6) << "axle " << a + 1;
    EXPECT_TRUE(out.active[a]);
  }
}

TEST(TractionController, BogieControlKeepsTheBogiesApart) {
  auto control = makeTractionController("bogie", kGains, kDt, ReferenceAxleDetector());
  EXPECT_EQ(control->controllers(), 2);
  ControlOutputs out;
  // Only the rear bogie has an axle above target.
  control->update(inputsWithCreep({0.02, 0.05, 0.03, 0.10, 0.01, 0.02}), out);
  EXPECT_EQ(out.reference_axle[0], 2);
  EXPECT_EQ(out.reference_axle[1], 4);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(out.reduction_Nm[a], 0.0) << "front bogie must not react to the rear bogie's slip";
    EXPECT_FALSE(out.active[a]);
  }
  for (int a = 3; a < 6; ++a) {
    EXPECT_LT(out.reduction_Nm[a], 0.0);
    EXPECT_DOUBLE_EQ(out.reduction_Nm[a], out.reduction_Nm[3]);
  }
}

TEST(TractionController, AxleControlActsOnEachSlippingAxleAlone) {
  auto control = makeTractionController("axle", kGains, kDt, ReferenceAxleDetector());
  EXPECT_EQ(control->controllers(), 6);
  ControlOutputs out;
  control->update(inputsWithCreep({0.08, 0.05, 0.03, 0.10, 0.01, 0.02}), out);
  for (int a = 0; a < 6; ++a) EXPECT_EQ(out.reference_axle[a], a + 1);
  EXPECT_LT(out.reduction_Nm[0], 0.0);
  EXPECT_LT(out.reduction_Nm[3], out.reduction_Nm[0]);  // more excess, more reduction
  for (int a : {1, 2, 4, 5}) EXPECT_EQ(out.reduction_Nm[a], 0.0);
}

TEST(TractionController, RedistributionHandsTheReductionsToAxlesBelowTarget) {
  auto control = makeTractionController("axle", kGains, kDt, ReferenceAxleDetector(), /*redistribute=*/true);
  ControlOutputs out;
  const auto in = inputsWithCreep({0.08, 0.05, 0.03, 0.10, 0.069, 0.02});
  double previous = 0.0;
  for (int i = 0; i < 200; ++i) {
    control->update(in, out);
    const double taken = -(out.reduction_Nm[0] + out.reduction_Nm[3]);
    double given = 0.0;
    for (double r : out.redistribution_Nm) given += r;
    ASSERT_LE(given, taken + 1e-6) << "never more than the slipping axles gave up";
    for (int a : {0, 3}) ASSERT_EQ(out.redistribution_Nm[a], 0.0) << "slipping axles take nothing on";
    ASSERT_GE(out.redistribution_Nm[2], previous) << "an axle below target takes torque on gradually";
    previous = out.redistribution_Nm[2];
  }
  // The furthest below target has taken on the most; the one just below target the least.
  EXPECT_GT(out.redistribution_Nm[5], out.redistribution_Nm[1]);
  EXPECT_GT(out.redistribution_Nm[1], out.redistribution_Nm[4]);
  EXPECT_GT(out.redistribution_Nm[2], 0.0);
  auto plain = makeTractionController("axle", kGains, kDt, ReferenceAxleDetector());
  plain->update(in, out);
  for (double r : out.redistribution_Nm) EXPECT_EQ(r, 0.0);
}

}  // namespace
}  // namespace locosim
