// locosim — scenario runner (see scenario_runner.h).
#include "core/scenario_runner.h"

#include <chrono>
#include <ctime>
#include <stdexcept>

#include "model/locomotive_model.h"
#include "model/single_wheelset_model.h"

#ifndef LOCOSIM_VERSION
#define LOCOSIM_VERSION "0.0.0"
#endif

namespace locosim {

const char* locosimVersion() { return LOCOSIM_VERSION; }

std::unique_ptr<Model> makeModel(const Scenario& scenario) {
  if (scenario.model == "single_wheelset") return std::make_unique<SingleWheelsetModel>(scenario);
  if (scenario.model == "locomotive") return std::make_unique<LocomotiveModel>(scenario);
  throw std::invalid_argument("unknown model '" + scenario.model + "'");
}

RunSummary runScenario(const Scenario& scenario, ResultSink& sink, const RunMonitor& monitor) {
  auto model = makeModel(scenario);
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  summary.statistics = model->run(sink, monitor);
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  sink.setAttribute("/", "config", scenario.resolved_config);
  sink.setAttribute("/", "config_file", scenario.source_file);
  sink.setAttribute("/", "scenario", scenario.name);
  sink.setAttribute("/", "description", scenario.description);
  sink.setAttribute("/", "model", scenario.model);
  sink.setAttribute("/", "locosim_version", locosimVersion());
  sink.setAttribute("/", "created_utc", stamp);
  sink.setAttribute("/", "step_s", {scenario.simulation.step_s}, "s");
  sink.setAttribute("/", "control_period_s", {scenario.simulation.controlPeriod_s()}, "s");
  sink.setAttribute("/", "wall_time_s", {summary.wall_time_s}, "s");
  sink.commit();
  return summary;
}

}  // namespace locosim
