// Tests of the adhesion-optimum search against a brute-force scan of the Polach curve.
#include <gtest/gtest.h>

#include "contact/adhesion_limit.h"
#include "contact/friction_library.h"

namespace locosim {
namespace {

const ContactPatch kPatch{0.0052, 0.0164, 8.4e10, 4.1};
constexpr double kQ = 109545.0;

TEST(AdhesionOptimum, MatchesBruteForceScan) {
  const FrictionLibrary library = FrictionLibrary::withReferenceConditions();
  for (int c = 0; c < library.size(); ++c) {
    for (double speed : {1.0, 5.56, 12.5, 19.4}) {
      const PolachFriction& f = library.get(c).parameters;
      double best = 0.0, best_creep = 0.0;
      for (double s = 1e-5; s <= 1.0; s += 1e-5) {
        const double force = polachCreepForce(kQ, s, s * speed, kPatch, f);
        if (force > best) { best = force; best_creep = s; }
      }
      const AdhesionOptimum found = findAdhesionOptimum(kQ, speed, kPatch, f);
      EXPECT_NEAR(found.force_N, best, 1e-6 * best) << library.get(c).name << " at " << speed;
      EXPECT_NEAR(found.creep, best_creep, 2e-3) << library.get(c).name << " at " << speed;
      EXPECT_NEAR(found.coefficient, found.force_N / kQ, 1e-12);
    }
  }
}

TEST(AdhesionOptimum, BestGridCreepIsTheGridArgmax) {
  const PolachFriction wet = FrictionLibrary::withReferenceConditions().get(1).parameters;
  for (double speed : {12.5, 15.0, 19.44}) {
    const double chosen = bestGridCreep(kQ, speed, kPatch, wet, 0.01, 1.0);
    const double f_chosen = polachCreepForce(kQ, chosen, chosen * speed, kPatch, wet);
    for (int i = 1; i <= 100; ++i) {
      const double s = i * 0.01;
      EXPECT_LE(polachCreepForce(kQ, s, s * speed, kPatch, wet), f_chosen);
    }
  }
  // The wet optimum moves to smaller creep as speed (and so slip velocity) rises.
  EXPECT_GE(bestGridCreep(kQ, 12.5, kPatch, wet, 0.01, 1.0), bestGridCreep(kQ, 19.44, kPatch, wet, 0.01, 1.0));
}

TEST(AdhesionOptimumCache, RecomputesOnlyWhenInputsMove) {
  const PolachFriction dry = FrictionLibrary::withReferenceConditions().get(0).parameters;
  AdhesionOptimumCache cache(0.05, 10.0);
  const double a = cache.get(kQ, 5.56, 0, kPatch, dry).coefficient;
  EXPECT_NEAR(a, findAdhesionOptimum(kQ, 5.55, kPatch, dry).coefficient, 1e-4);
  const double wet = cache.get(kQ, 5.56, 1, kPatch, FrictionLibrary::withReferenceConditions().get(1).parameters).coefficient;
  EXPECT_LT(wet, a);
}

}  // namespace
}  // namespace locosim
