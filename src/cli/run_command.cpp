// locosim — `locosim run CONFIG [-o FILE.h5] [--quiet]`.
// Owns: loading the scenario, running it into a temporary HDF5 file renamed on success,
// the progress bar, Ctrl-C handling and the one-line summary. Exit codes: 0 done,
// 1 the run stopped (blow-up, runaway slip, I/O), 2 bad input, 130 interrupted.
#include "cli/run_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/progress_bar.h"
#include "core/errors.h"
#include "core/scenario_runner.h"
#include "io/hdf5_result_writer.h"
#include "io/scenario_loader.h"

namespace locosim {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void onInterrupt(int) { g_interrupted.store(true); }

struct RunOptions {
  std::string config;
  std::string output;
  bool quiet = false;
};

int runCommand(const RunOptions& options) {
  Scenario scenario;
  try {
    scenario = loadScenario(options.config);
  } catch (const ConfigError& e) {
    std::cerr << "locosim: error: " << e.what() << "\n";
    return 2;
  }
  const std::string output = options.output.empty() ? "results/" + scenario.name + ".h5" : options.output;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  try {
    Hdf5ResultWriter writer(output);
    ProgressBar bar(!options.quiet);
    RunMonitor monitor;
    monitor.progress = [&bar](double fraction) { bar.update(fraction); };
    monitor.cancel = &g_interrupted;
    const RunSummary summary = runScenario(scenario, writer, monitor);
    bar.finish();
    std::printf("%s: simulated %.3f s (%lld steps) in %.3f s wall time, real-time factor %.0f -> %s\n",
                scenario.name.c_str(), summary.statistics.simulated_time_s, summary.statistics.steps,
                summary.wall_time_s, summary.realTimeFactor(), output.c_str());
    return 0;
  } catch (const RunCancelled& e) {
    std::cerr << "\nlocosim: " << e.what() << "; no result file written\n";
    return 130;
  } catch (const SimulationError& e) {
    std::cerr << "\nlocosim: run stopped: " << e.what() << "; no result file written\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "\nlocosim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write every signal to an HDF5 file.");
  run->add_option("CONFIG", options->config, "scenario config file (YAML), e.g. configs/case1_constant_speed.yaml")
      ->required();
  run->add_option("-o,--output", options->output, "result file (default: results/<config name>.h5)");
  run->add_flag("-q,--quiet", options->quiet, "no progress bar (it is also off when stderr is not a terminal)");
  run->callback([options, &exit_code]() { exit_code = runCommand(*options); });
}

}  // namespace locosim
