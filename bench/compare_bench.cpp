// locosim — throughput of `locosim compare`: four variants of configs/case1_locomotive.yaml
// (one PI controller for the locomotive, per bogie and per axle on the AC torque-source drive,
// and per axle on induction motors), built as `compare` builds them (io/variant_config.h), each
// written to its own HDF5 file at the config's output settings, run one after the other and two
// at a time. Counters: `wall_s` (all four variants), `runs_per_hour`, `real_time_factor`
// (simulated seconds of all variants per wall second) and `cost_per_step_us` (wall microseconds
// per integration step of all variants).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel_runs.h"
#include "core/run_cost_estimate.h"
#include "core/scenario_runner.h"
#include "io/hdf5_result_writer.h"
#include "io/variant_config.h"
#include "scenario_timing.h"

namespace {

struct CompareVariant {
  const char* configuration;
  const char* drive;
};

const CompareVariant kVariants[] = {{"locomotive", "ac_torque_source"},
                                    {"bogie", "ac_torque_source"},
                                    {"axle", "ac_torque_source"},
                                    {"axle", "ac_induction"}};

std::vector<locosim::Scenario> variantScenarios() {
  const std::string path = std::string(LOCOSIM_SOURCE_DIR) + "/configs/case1_locomotive.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<locosim::Scenario> scenarios;
  for (const CompareVariant& v : kVariants) {
    scenarios.push_back(locosim::loadVariantScenario(text.str(), path, v.configuration, v.drive));
    scenarios.back().name += std::string("_") + v.configuration + "_" + v.drive;
  }
  return scenarios;
}

/// Runs every variant, `jobs` at a time, as `compare` does (core/parallel_runs.h: the costliest
/// first, a pool of threads taking the next variant, the writers encoding in the background only
/// while a core is spare).
void runVariants(benchmark::State& state, std::size_t jobs) {
  const std::vector<locosim::Scenario> scenarios = variantScenarios();
  std::vector<double> costs;
  for (const locosim::Scenario& s : scenarios) costs.push_back(locosim::estimatedRunCost_s(s));
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  locosim::bench::RunTotals totals;
  for (auto _ : state) {
    std::vector<locosim::RunSummary> summaries(scenarios.size());
    auto run = [&](std::size_t i, const std::atomic<bool>& spare_core) {
      const std::string output = "/tmp/locosim_bench_" + scenarios[i].name + "_" + std::to_string(getpid()) + ".h5";
      {
        locosim::Hdf5ResultWriter writer(output);
        writer.setOutputSettings(scenarios[i].output);
        writer.setBackgroundEncoding(&spare_core);
        summaries[i] = locosim::runScenario(scenarios[i], writer);
      }
      std::remove(output.c_str());
    };
    const auto start = std::chrono::steady_clock::now();
    locosim::runInParallel(costs, jobs, cores, run);
    totals.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const locosim::RunSummary& s : summaries) totals.add(s);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["wall_s"] = totals.wall_s / iterations;
  state.counters["runs_per_hour"] = 3600.0 * static_cast<double>(scenarios.size()) * iterations / totals.wall_s;
  totals.report(state);
}

void BM_CompareCase1Locomotive_FourVariants_Serial(benchmark::State& state) { runVariants(state, 1); }
BENCHMARK(BM_CompareCase1Locomotive_FourVariants_Serial)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_CompareCase1Locomotive_FourVariants_TwoJobs(benchmark::State& state) { runVariants(state, 2); }
BENCHMARK(BM_CompareCase1Locomotive_FourVariants_TwoJobs)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
