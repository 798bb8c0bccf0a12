// locosim — whole scenario runs, with HDF5 output at the config's output settings or into a sink
// that drops the rows. Every benchmark reports the counters `real_time_factor` (simulated seconds
// per wall second) and `cost_per_step_us` (wall microseconds per integration step, setup,
// output and commit included).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "scenario_timing.h"

namespace {

using locosim::bench::runScenarioBenchmark;

/// `duration_s` > 0 replaces the config's simulation.duration_s.
void runWithHdf5(benchmark::State& state, const char* config, double duration_s = 0.0) {
  std::vector<locosim::ConfigOverride> overrides;
  if (duration_s > 0.0) overrides.push_back({"simulation.duration_s", std::to_string(duration_s)});
  runScenarioBenchmark(state, config, overrides, true);
}

void BM_Case1ConstantSpeed_Hdf5(benchmark::State& state) { runWithHdf5(state, "case1_constant_speed.yaml"); }
BENCHMARK(BM_Case1ConstantSpeed_Hdf5)->Unit(benchmark::kMillisecond);

// Case 1 at the default output settings (100 Hz rows) instead of its config's every step.
void BM_Case1ConstantSpeed_Hdf5DefaultOutput(benchmark::State& state) {
  runScenarioBenchmark(state, "case1_constant_speed.yaml", {{"output.sample_period_s", "0.01"}}, true);
}
BENCHMARK(BM_Case1ConstantSpeed_Hdf5DefaultOutput)->Unit(benchmark::kMillisecond);

void BM_Case2Acceleration_Hdf5(benchmark::State& state) { runWithHdf5(state, "case2_acceleration.yaml"); }
BENCHMARK(BM_Case2Acceleration_Hdf5)->Unit(benchmark::kMillisecond);

// The fixed cost of a single-wheelset run with a result file (file, datasets, attributes,
// provenance, commit): Case 1 cut to 10 steps.
void BM_Case1ConstantSpeed_TenSteps_Hdf5(benchmark::State& state) { runWithHdf5(state, "case1_constant_speed.yaml", 0.01); }
BENCHMARK(BM_Case1ConstantSpeed_TenSteps_Hdf5)->Unit(benchmark::kMillisecond);

/// The model alone (rows dropped). `drive` and `configuration`, when given, replace the
/// config's power_plant.drive and control.configuration (the drive data sections are in the configs).
void runWithoutOutput(benchmark::State& state, const char* config, const char* drive = nullptr,
                      const char* configuration = nullptr) {
  std::vector<locosim::ConfigOverride> overrides;
  if (drive) overrides.push_back({"power_plant.drive", drive});
  if (configuration) overrides.push_back({"control.configuration", configuration});
  runScenarioBenchmark(state, config, overrides, false);
}

void BM_Case2Acceleration_NoOutput(benchmark::State& state) { runWithoutOutput(state, "case2_acceleration.yaml"); }
BENCHMARK(BM_Case2Acceleration_NoOutput)->Unit(benchmark::kMillisecond);

void BM_Case1ConstantSpeed_NoOutput(benchmark::State& state) { runWithoutOutput(state, "case1_constant_speed.yaml"); }
BENCHMARK(BM_Case1ConstantSpeed_NoOutput)->Unit(benchmark::kMillisecond);

// The full Co-Co model (Simbody, 28 degrees of freedom). Without output the run is
// single-threaded; with HDF5 output the writer thread overlaps the file I/O.
void BM_Case1Locomotive_SingleThread(benchmark::State& state) { runWithoutOutput(state, "case1_locomotive.yaml"); }
BENCHMARK(BM_Case1Locomotive_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);

// The same with induction motors: one inverter per axle, and one per bogie (equal setup cost;
// the bogie inverters solve their group's shared stator frequency every step).
void BM_Case1Locomotive_AcInductionAxle_SingleThread(benchmark::State& state) {
  runWithoutOutput(state, "case1_locomotive.yaml", "ac_induction", "axle");
}
BENCHMARK(BM_Case1Locomotive_AcInductionAxle_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Case1Locomotive_AcInductionBogie_SingleThread(benchmark::State& state) {
  runWithoutOutput(state, "case1_locomotive.yaml", "ac_induction", "bogie");
}
BENCHMARK(BM_Case1Locomotive_AcInductionBogie_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Case1Locomotive_Hdf5(benchmark::State& state) { runWithHdf5(state, "case1_locomotive.yaml"); }
BENCHMARK(BM_Case1Locomotive_Hdf5)->Unit(benchmark::kMillisecond)->Iterations(2);

// The spatial model (9 free bodies, 54 degrees of freedom, wheel-rail contact from the
// profile table) against its planar twin, 10 s on straight track at 40 km/h under notch 8.
void BM_TangentPlanar_SingleThread(benchmark::State& state) { runWithoutOutput(state, "tangent_planar.yaml"); }
BENCHMARK(BM_TangentPlanar_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);
void BM_TangentSpatial_SingleThread(benchmark::State& state) { runWithoutOutput(state, "tangent_spatial.yaml"); }
BENCHMARK(BM_TangentSpatial_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);
void BM_TangentSpatial_Hdf5(benchmark::State& state) { runWithHdf5(state, "tangent_spatial.yaml"); }
BENCHMARK(BM_TangentSpatial_Hdf5)->Unit(benchmark::kMillisecond)->Iterations(2);
// Case 1 (20 km/h held, dry-wet-dry, PI control per axle) on the spatial model at its 0.5 ms
// step, against BM_Case1Locomotive_SingleThread (planar, 1 ms).
void BM_Case1Spatial_SingleThread(benchmark::State& state) { runWithoutOutput(state, "case1_spatial.yaml"); }
BENCHMARK(BM_Case1Spatial_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(2);
// The heavy-haul curve at balance speed, coasting: 55 s through 820 m of tangent, transitions and R = 300 m.
void BM_CurveSpatial_SingleThread(benchmark::State& state) { runWithoutOutput(state, "curve_spatial.yaml"); }
BENCHMARK(BM_CurveSpatial_SingleThread)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
