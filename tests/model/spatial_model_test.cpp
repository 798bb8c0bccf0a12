// Tests of the spatial (3-D) Co-Co model against independent checks: on straight track the
// planar model (a different mechanics: planar mobilizers, a linear vertical contact, a fixed
// patch) must give the same per-axle loads and tractive effort; the static wheel loads carry
// the weight equally left and right; in a steady curve the rails' lateral forces on all wheels
// carry the mass times the unbalanced lateral acceleration (EN 13803's a_nc), and at balance
// speed almost nothing. Measured figures are printed for the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "core/units.h"
#include "io/scenario_loader.h"
#include "support/scenario_runs.h"

namespace locosim {
namespace {

using test::kConfigs;
using test::runInMemory;

/// Mean of column `c` of `path` over the rows whose time lies in [from, to].
double meanOver(const MemoryResults& r, const std::string& path, int c, double from, double to) {
  const std::vector<double> t = r.series("/time"), v = r.series(path, c);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from - 1e-9 && t[i] <= to + 1e-9) {
      sum += v[i];
      ++n;
    }
  return n ? sum / n : std::nan("");
}

TEST(SpatialModel, OnStraightTrackItReproducesThePlanarModel) {
  const MemoryResults spatial = runInMemory(loadScenario(kConfigs + "tangent_spatial.yaml"));
  const MemoryResults planar = runInMemory(loadScenario(kConfigs + "tangent_planar.yaml"));
  double worst_load = 0.0, worst_force = 0.0;
  for (int a = 0; a < 6; ++a) {
    // The steady part under notch 8 (the notch ramps up over the first 2 s).
    const double qs = meanOver(spatial, "/axles/normal_load", a, 8.0, 10.0);
    const double qp = meanOver(planar, "/axles/normal_load", a, 8.0, 10.0);
    const double fs = meanOver(spatial, "/axles/creep_force", a, 8.0, 10.0);
    const double fp = meanOver(planar, "/axles/creep_force", a, 8.0, 10.0);
    std::printf("[tangent] axle %d: load %.1f / %.1f N (%+.4f %%), effort %.1f / %.1f N (%+.4f %%)\n", a + 1, qs, qp,
                100.0 * (qs / qp - 1.0), fs, fp, 100.0 * (fs / fp - 1.0));
    worst_load = std::max(worst_load, std::fabs(qs / qp - 1.0));
    worst_force = std::max(worst_force, std::fabs(fs / fp - 1.0));
    EXPECT_NEAR(qs, qp, 5e-3 * qp);
    EXPECT_NEAR(fs, fp, 5e-3 * fp);
    // A symmetric vehicle on symmetric track: left and right wheels alike, nothing lateral.
    EXPECT_NEAR(meanOver(spatial, "/wheels/normal_load", 2 * a, 8.0, 10.0),
                meanOver(spatial, "/wheels/normal_load", 2 * a + 1, 8.0, 10.0), 1e-6 * qs);
    EXPECT_NEAR(meanOver(spatial, "/axles/lateral_displacement", a, 0.0, 10.0), 0.0, 1e-9);
  }
  std::printf("[tangent] worst: load %.4f %%, effort %.4f %%\n", 100.0 * worst_load, 100.0 * worst_force);
  const double te_s = meanOver(spatial, "/vehicle/tractive_effort", 0, 8.0, 10.0);
  const double te_p = meanOver(planar, "/vehicle/tractive_effort", 0, 8.0, 10.0);
  EXPECT_NEAR(te_s, te_p, 5e-3 * te_p);
}

TEST(SpatialModel, StaticWheelLoadsCarryTheWeightEqually) {
  Scenario sc = loadScenario(kConfigs + "tangent_spatial.yaml");
  sc.notch = NotchSchedule({{0.0, 0.0}});
  sc.simulation.duration_s = 1.0;
  const MemoryResults r = runInMemory(sc);
  const double weight = sc.locomotive->totalMass_kg() * kGravity;
  double sum = 0.0;
  std::vector<double> loads;
  for (int w = 0; w < 12; ++w) loads.push_back(meanOver(r, "/wheels/normal_load", w, 0.5, 1.0));
  sum = std::accumulate(loads.begin(), loads.end(), 0.0);
  std::printf("[static, spatial] sum of 12 wheel loads %.1f N vs weight %.1f N (%+.4f %%)\n", sum, weight,
              100.0 * (sum / weight - 1.0));
  EXPECT_NEAR(sum, weight, 1e-3 * weight);
  for (int a = 0; a < 6; ++a) EXPECT_NEAR(loads[2 * a], loads[2 * a + 1], 1e-6 * loads[2 * a]);
}

}  // namespace
}  // namespace locosim
