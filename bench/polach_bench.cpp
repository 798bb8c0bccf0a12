// locosim — cost of one Polach creep-force evaluation and of one adhesion-optimum search.
#include <benchmark/benchmark.h>

#include "contact/adhesion_limit.h"
#include "contact/friction_library.h"
#include "contact/polach.h"

namespace {

const locosim::ContactPatch kPatch{0.0052, 0.0164, 8.4e10, 4.1};
constexpr double kWheelLoad_N = 109545.0;

void BM_PolachCreepForce(benchmark::State& state) {
  const auto friction = locosim::FrictionLibrary::withReferenceConditions().get(0).parameters;
  double creep = 0.0;
  for (auto _ : state) {
    creep += 1e-6;
    if (creep > 0.3) creep = 0.0;
    benchmark::DoNotOptimize(locosim::polachCreepForce(kWheelLoad_N, creep, creep * 5.56, kPatch, friction));
  }
}
BENCHMARK(BM_PolachCreepForce);

void BM_AdhesionOptimumSearch(benchmark::State& state) {
  const auto friction = locosim::FrictionLibrary::withReferenceConditions().get(1).parameters;
  double speed = 5.0;
  for (auto _ : state) {
    speed = speed > 20.0 ? 5.0 : speed + 0.01;
    benchmark::DoNotOptimize(locosim::findAdhesionOptimum(kWheelLoad_N, speed, kPatch, friction));
  }
}
BENCHMARK(BM_AdhesionOptimumSearch);

}  // namespace
