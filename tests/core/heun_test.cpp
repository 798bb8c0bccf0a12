// Tests of the Heun integrator: exactness for a linear ODE step and second-order convergence.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/heun.h"

namespace locosim {
namespace {

double integrateDecay(double h, double t_end) {
  std::array<double, 1> x{1.0};
  const long long steps = std::llround(t_end / h);
  for (long long n = 0; n < steps; ++n)
    heunStep(x, n * h, h, [](int, double, const std::array<double, 1>& s, std::array<double, 1>& d) { d[0] = -s[0]; });
  return x[0];
}

TEST(Heun, OneStepIsTheSecondOrderTaylorPolynomial) {
  const double h = 0.1;
  EXPECT_NEAR(integrateDecay(h, h), 1.0 - h + h * h / 2.0, 1e-15);
}

TEST(Heun, GlobalErrorIsSecondOrder) {
  const double exact = std::exp(-1.0);
  const double e1 = std::fabs(integrateDecay(0.01, 1.0) - exact);
  const double e2 = std::fabs(integrateDecay(0.005, 1.0) - exact);
  EXPECT_NEAR(e1 / e2, 4.0, 0.05);
}

TEST(Heun, PassesStageAndTimeToTheDerivative) {
  std::array<double, 1> x{0.0};
  int stages_seen = 0;
  heunStep(x, 2.0, 0.5, [&](int stage, double t, const std::array<double, 1>&, std::array<double, 1>& d) {
    EXPECT_DOUBLE_EQ(t, stage == 0 ? 2.0 : 2.5);
    stages_seen |= 1 << stage;
    d[0] = stage == 0 ? 1.0 : 3.0;  // input held at start and end of the step
  });
  EXPECT_EQ(stages_seen, 3);
  EXPECT_DOUBLE_EQ(x[0], 0.5 * 0.5 * (1.0 + 3.0));
}

}  // namespace
}  // namespace locosim
