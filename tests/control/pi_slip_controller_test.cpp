// Tests of the PI slip controller on excess slip (6.22)–(6.25) and its anti-windup, and of
// the slip estimate (6.3).
#include <gtest/gtest.h>

#include "control/pi_slip_controller.h"
#include "control/slip_estimator.h"

namespace locosim {
namespace {

constexpr double kDt = 1e-3;

TEST(SlipEstimator, IsRelativeSlipWithLowSpeedGuard) {
  EXPECT_DOUBLE_EQ(estimateCreep(5.5, 5.0, 0.5), 0.1);
  EXPECT_DOUBLE_EQ(estimateCreep(0.1, 0.0, 0.5), 0.2);  // guard: V below the floor
  EXPECT_DOUBLE_EQ(estimateCreep(4.5, 5.0, 0.5), -0.1);
}

TEST(PiSlipController, DoesNothingBelowTarget) {
  PiSlipController controller(PiGains{3e6, 1e7}, kDt);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(controller.update(0.07, 0.05, 46000.0), 0.0);
    EXPECT_FALSE(controller.active());
  }
  EXPECT_EQ(controller.integral(), 0.0);
}

TEST(PiSlipController, ReducesTorqueOnExcessSlip) {
  PiSlipController controller(PiGains{3e6, 1e7}, kDt);
  // First sample: proportional part K_P·e plus one step of integral.
  const double e = 0.07 - 0.08;
  EXPECT_NEAR(controller.update(0.07, 0.08, 46000.0), 3e6 * e + 1e7 * e * kDt, 1e-9);
  EXPECT_TRUE(controller.active());
  // Held excess slip: the integral keeps growing the reduction.
  double last = 0.0;
  for (int i = 0; i < 100; ++i) last = controller.update(0.07, 0.08, 46000.0);
  EXPECT_NEAR(last, 3e6 * e + 1e7 * e * kDt * 101, 1e-6);
}

TEST(PiSlipController, ProportionalOnlyHasNoMemory) {
  PiSlipController controller(PiGains{3e6, 0.0}, kDt);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(controller.update(0.1, 0.11, 50000.0), -3e4, 1e-9);
  EXPECT_EQ(controller.update(0.1, 0.09, 50000.0), 0.0);
}

TEST(PiSlipController, ReductionIsReleasedButNeverAddsTorque) {
  PiSlipController controller(PiGains{3e6, 1e7}, kDt);
  for (int i = 0; i < 500; ++i) controller.update(0.07, 0.10, 46000.0);
  const double wound = controller.integral();
  ASSERT_LT(wound, 0.0);
  // Creep falls below target: the integral unwinds at rate e, P part is off.
  double reduction = controller.update(0.07, 0.02, 46000.0);
  EXPECT_NEAR(controller.integral(), wound + 0.05 * kDt, 1e-12);
  EXPECT_NEAR(reduction, 1e7 * controller.integral(), 1e-6);
  for (int i = 0; i < 100000; ++i) {
    reduction = controller.update(0.07, 0.02, 46000.0);
    ASSERT_LE(reduction, 0.0);
    ASSERT_LE(controller.integral(), 0.0);
  }
  EXPECT_EQ(reduction, 0.0);
  EXPECT_FALSE(controller.active());
}

TEST(PiSlipController, DoesNotWindBelowZeroTorque) {
  PiSlipController controller(PiGains{0.0, 1e7}, kDt);
  const double reference = 20000.0;
  for (int i = 0; i < 100000; ++i) controller.update(0.07, 1.0, reference);
  // The integral part may cancel the reference but not run away beyond it.
  EXPECT_GE(1e7 * controller.integral(), -reference - 1e7 * 1.0 * kDt);
}

}  // namespace
}  // namespace locosim
