// locosim — the cost model of a run (docs/performance.md): how a full-model run's cost grows
// with the integration scheme, the simulated time, the output rate and the model's dimensions.
// Every benchmark reports `real_time_factor` (simulated seconds per wall second) and
// `cost_per_step_us` (wall microseconds per integration step).
#include <benchmark/benchmark.h>

#include <string>

#include "scenario_timing.h"

namespace {

using locosim::bench::runScenarioBenchmark;

const char* const kSchemes[] = {"heun", "semi_implicit_euler", "rk_merson", "semi_explicit_euler2", "multirate"};

// The schemes on the planar Case 1 (1 ms step, no output).
void BM_PlanarCase1_Scheme(benchmark::State& state) {
  const char* scheme = kSchemes[state.range(0)];
  state.SetLabel(scheme);
  runScenarioBenchmark(state, "case1_locomotive.yaml", {{"simulation.integrator", scheme}}, false);
}
BENCHMARK(BM_PlanarCase1_Scheme)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(2);

// The planar Case 1 with HDF5 output at the default output settings (100 Hz rows, all groups,
// compressed) under each scheme: the figure the speed target is set in.
void BM_PlanarCase1_Hdf5DefaultOutput(benchmark::State& state) {
  const char* scheme = kSchemes[state.range(0)];
  state.SetLabel(scheme);
  runScenarioBenchmark(state, "case1_locomotive.yaml",
                       {{"simulation.integrator", scheme}, {"output.sample_period_s", "0.01"}}, true);
}
BENCHMARK(BM_PlanarCase1_Hdf5DefaultOutput)->Arg(0)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(3);

// The multirate scheme's body step: 1, 2, 5 and 10 ms, no output.
void BM_PlanarCase1_MultirateBodyStepMs(benchmark::State& state) {
  runScenarioBenchmark(state, "case1_locomotive.yaml",
                       {{"simulation.integrator", "multirate"},
                        {"simulation.body_step_s", std::to_string(1e-3 * static_cast<double>(state.range(0)))}},
                       false);
}
BENCHMARK(BM_PlanarCase1_MultirateBodyStepMs)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(2);

// Fixed and per-second cost: planar Case 1 cut to 1, 3 and 10 s, HDF5 at the default output
// settings (100 Hz rows, all groups, compressed).
void BM_PlanarCase1_Duration(benchmark::State& state) {
  const std::string duration = std::to_string(state.range(0));
  runScenarioBenchmark(state, "case1_locomotive.yaml",
                       {{"simulation.duration_s", duration}, {"output.sample_period_s", "0.01"}}, true);
}
BENCHMARK(BM_PlanarCase1_Duration)->Arg(1)->Arg(3)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(2);

// Output rate: planar Case 1 with rows every 1, 10 and 100 ms (1 kHz is the config's own).
void BM_PlanarCase1_OutputPeriodMs(benchmark::State& state) {
  const std::string period = std::to_string(state.range(0) * 1e-3);
  runScenarioBenchmark(state, "case1_locomotive.yaml", {{"output.sample_period_s", period}}, true);
}
BENCHMARK(BM_PlanarCase1_OutputPeriodMs)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(2);

// The spatial Case 1 (54 coordinates, profile contact): semi-implicit Euler at its 1 ms step
// against Heun at the 0.5 ms Heun needs there (docs/model.md, "Step").
void BM_SpatialCase1_SemiImplicitEuler1ms(benchmark::State& state) {
  runScenarioBenchmark(state, "case1_spatial.yaml",
                       {{"simulation.integrator", "semi_implicit_euler"}, {"simulation.step_s", "0.001"}}, false);
}
BENCHMARK(BM_SpatialCase1_SemiImplicitEuler1ms)->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_SpatialCase1_Heun05ms(benchmark::State& state) {
  runScenarioBenchmark(state, "case1_spatial.yaml",
                       {{"simulation.integrator", "heun"}, {"simulation.step_s", "0.0005"}}, false);
}
BENCHMARK(BM_SpatialCase1_Heun05ms)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
