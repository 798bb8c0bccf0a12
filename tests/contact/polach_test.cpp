// Tests of the Polach creep force against independent limits: Kalker's linear theory at
// small creep, saturation at μ·Q, zero at zero creep, odd symmetry, safety at zero load
// and speed; against an independent evaluation of Polach's published formula (its C-form); and
// the adhesion optimum search against a brute-force scan of that independent evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "contact/adhesion_limit.h"
#include "contact/friction_library.h"
#include "contact/polach.h"
#include "support/polach_reference.h"

namespace locosim {
namespace {

const ContactPatch kPatch{0.0052, 0.0164, 8.4e10, 4.1};
constexpr double kQ = 109545.0;  // N, SPEC §6

PolachFriction dry() { return FrictionLibrary::withReferenceConditions().get(0).parameters; }
PolachFriction wet() { return FrictionLibrary::withReferenceConditions().get(1).parameters; }

TEST(Polach, SmallCreepSlopeEqualsReducedKalkerSlope) {
  for (const PolachFriction& f : {dry(), wet()}) {
    // Kalker's linear theory, reduced by Polach's (k_A + k_S)/2: G·a·b·C11·(k_A+k_S)/2.
    const double kalker = kPatch.shear_modulus_Pa * kPatch.semi_axis_a_m * kPatch.semi_axis_b_m *
                          kPatch.kalker_c11 * (f.reduction_kA + f.reduction_kS) / 2.0;
    for (double speed : {0.0, 5.56, 20.0}) {
      const double s = 1e-7;
      const double slope = polachCreepForce(kQ, s, s * speed, kPatch, f) / s;
      EXPECT_NEAR(slope, kalker, 1e-4 * kalker) << "speed " << speed;
    }
    EXPECT_NEAR(polachSmallCreepSlope(kPatch, f), kalker, 1e-9 * kalker);
  }
}

TEST(Polach, SaturatesAtMuTimesLoad) {
  // With no slip-velocity fall (B = 0) the force tends to μ_s·Q as creep grows.
  PolachFriction f = dry();
  f.decay_B_s_per_m = 0.0;
  const double far = polachCreepForce(kQ, 1e4, 0.0, kPatch, f);
  EXPECT_NEAR(far, f.mu_static * kQ, 1e-3 * f.mu_static * kQ);
  // With B > 0 it tends to μ(w)·Q with μ(w) → A·μ_s at large slip velocity.
  const PolachFriction g = dry();
  const double creep = 50.0, w = 500.0;
  const double expected = polachFrictionCoefficient(g, w) * kQ;
  EXPECT_NEAR(polachCreepForce(kQ, creep, w, kPatch, g), expected, 2e-3 * expected);
  EXPECT_NEAR(polachFrictionCoefficient(g, 1e6), g.ratio_A * g.mu_static, 1e-12);
  // And never exceeds μ(w)·Q anywhere.
  for (double s = 1e-4; s < 2.0; s *= 1.2)
    EXPECT_LE(polachCreepForce(kQ, s, s * 5.56, kPatch, g), polachFrictionCoefficient(g, s * 5.56) * kQ * 1.0000001);
}

TEST(Polach, ZeroAtZeroCreepAndOddInCreep) {
  EXPECT_EQ(polachCreepForce(kQ, 0.0, 0.0, kPatch, dry()), 0.0);
  for (double s : {1e-5, 0.01, 0.07, 0.3, 1.0}) {
    const double w = s * 5.56;
    EXPECT_DOUBLE_EQ(polachCreepForce(kQ, -s, -w, kPatch, dry()), -polachCreepForce(kQ, s, w, kPatch, dry()));
    EXPECT_GT(polachCreepForce(kQ, s, w, kPatch, dry()), 0.0);
  }
}

TEST(Polach, SafeAtZeroLoadZeroFrictionAndStandstill) {
  EXPECT_EQ(polachCreepForce(0.0, 0.1, 0.5, kPatch, dry()), 0.0);
  EXPECT_EQ(polachCreepForce(-10.0, 0.1, 0.5, kPatch, dry()), 0.0);
  PolachFriction none = dry();
  none.mu_static = 0.0;
  EXPECT_EQ(polachCreepForce(kQ, 0.1, 0.5, kPatch, none), 0.0);
  const double standstill = polachCreepForce(kQ, 0.05, 0.0, kPatch, dry());
  EXPECT_TRUE(std::isfinite(standstill));
  EXPECT_GT(standstill, 0.0);
}

TEST(Polach, AgreesWithAnIndependentEvaluationOfThePublishedFormula) {
  // The built-in conditions against the SPEC's values typed into the paper's form.
  const struct { PolachFriction code; test::PolachReferenceData paper; } cases[] = {{dry(), test::specDry()},
                                                                                    {wet(), test::specWet()}};
  for (const auto& c : cases)
    for (double speed : {0.5, 5.56, 19.44})
      for (double s = 1e-5; s < 1.5; s *= 1.7) {
        const double expected = test::polachReferenceForce(c.paper, kQ, s, s * speed);
        EXPECT_NEAR(polachCreepForce(kQ, s, s * speed, kPatch, c.code), expected, 1e-10 * expected)
            << "creep " << s << " at " << speed << " m/s";
        EXPECT_NEAR(polachCreepForce(0.6 * kQ, -s, -s * speed, kPatch, c.code),
                    test::polachReferenceForce(c.paper, 0.6 * kQ, -s, -s * speed), 1e-10 * expected);
      }
}

TEST(Polach, AdhesionOptimumSearchFindsTheBruteForceMaximum) {
  // A dense scan (10⁵ points to creep 1) of the independent evaluation against the search.
  for (const auto& [code, paper] : {std::pair{dry(), test::specDry()}, std::pair{wet(), test::specWet()}})
    for (double speed : {2.0, 20.0 / 3.6, 70.0 / 3.6}) {
      double best_creep = 0.0, best = 0.0;
      for (int k = 1; k <= 100000; ++k) {
        const double s = k * 1e-5, F = test::polachReferenceForce(paper, kQ, s, s * speed);
        if (F > best) { best = F; best_creep = s; }
      }
      const AdhesionOptimum found = findAdhesionOptimum(kQ, speed, kPatch, code);
      std::printf("[optimum] mu_s %.2f at %.2f m/s: search creep %.5f, %.1f N; scan %.5f, %.1f N\n", paper.mu_s, speed,
                  found.creep, found.force_N, best_creep, best);
      EXPECT_NEAR(found.creep, best_creep, 2e-4 + 0.01 * best_creep);
      EXPECT_NEAR(found.force_N, best, 1e-6 * best);
      EXPECT_GE(found.force_N, best * (1.0 - 1e-9)) << "the search is at least as good as the scan";
    }
}

}  // namespace
}  // namespace locosim
