// Tests of the strict scenario loader: the reference configs load to the SPEC values, and
// every kind of bad input is rejected with a message naming file, line, key, value and
// what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "support/scenario_runs.h"
#include "core/units.h"
#include "io/scenario_loader.h"

namespace locosim {
namespace {

const std::string kCase1 = std::string(LOCOSIM_SOURCE_DIR) + "/configs/case1_constant_speed.yaml";
const std::string kCase2 = std::string(LOCOSIM_SOURCE_DIR) + "/configs/case2_acceleration.yaml";

using test::readFile;

/// `text` with the first occurrence of `from` replaced by `to` (the test fails if absent).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in config";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The ConfigError message for loading `text`, or "" if it loads.
std::string errorOf(const std::string& text) {
  try {
    loadScenarioText(text, "bad.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, Case1LoadsTheReferenceValues) {
  const Scenario sc = loadScenario(kCase1);
  EXPECT_EQ(sc.name, "case1_constant_speed");
  EXPECT_EQ(sc.motion, MotionMode::ConstantSpeed);
  EXPECT_NEAR(sc.initial_speed_m_s, kmhToMps(20.0), 1e-12);
  EXPECT_NEAR(sc.staticWheelLoad_N(), 109545.0, 0.5);  // SPEC §6
  EXPECT_DOUBLE_EQ(sc.wheelset.wheel_radius_m, 0.5335);
  EXPECT_EQ(sc.simulation.control_every_steps, 1);
  EXPECT_EQ(sc.friction_schedule.segments().size(), 3u);
  EXPECT_EQ(sc.friction.get(sc.friction_schedule.conditionAt(7.0, 0.0)).name, "wet");
  EXPECT_DOUBLE_EQ(sc.control.gains.kp_Nm, 1.5e6);
  EXPECT_NE(sc.resolved_config.find("creep_speed_floor_m_s"), std::string::npos);
}

TEST(ScenarioLoader, Case2LoadsWithDefaultsResolved) {
  const Scenario sc = loadScenario(kCase2);
  EXPECT_EQ(sc.motion, MotionMode::TrainDynamics);
  EXPECT_DOUBLE_EQ(sc.control.gains.ki_Nm_per_s, 0.0);
  EXPECT_NEAR(sc.power_plant.speed_limit_m_s, kmhToMps(70.0), 1e-12);
  EXPECT_EQ(sc.control.creep_target.rule(), CreepTarget::Rule::SpeedDependentOptimum);
  EXPECT_NE(sc.resolved_config.find("wet"), std::string::npos);
}

TEST(ScenarioLoader, MissingFileIsNamed) {
  try {
    loadScenario("configs/no_such_file.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "configs/no_such_file.yaml: no such config file");
  }
}

TEST(ScenarioLoader, UnknownKeyIsNamedWithTheValidOnes) {
  // A misspelt required key: reported as missing, with the misspelling pointed out.
  const std::string message = errorOf(replaced(readFile(kCase1), "  step_s: 0.001", "  stepsize_s: 0.001"));
  EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("missing required key 'simulation.step_s' (is 'stepsize_s' a misspelling?)"),
            std::string::npos) << message;
  // An extra key: reported as unknown, with the valid keys of its section.
  const std::string extra = errorOf(replaced(readFile(kCase1), "  step_s: 0.001", "  step_s: 0.001\n  colour: red"));
  EXPECT_NE(extra.find("bad.yaml:11:3: unknown key 'simulation.colour'; valid keys in 'simulation' are: "),
            std::string::npos) << extra;
  EXPECT_NE(extra.find("duration_s"), std::string::npos) << extra;
  EXPECT_NE(extra.find("max_creep"), std::string::npos) << extra;
}

TEST(ScenarioLoader, OutOfRangeValueIsNamedWithTheRange) {
  const std::string message = errorOf(replaced(readFile(kCase1), "kp_Nm: 1.5e6", "kp_Nm: -1.5e6"));
  EXPECT_NE(message.find("control.kp_Nm = '-1.5e6': is out of range; expected a finite number in 0"), std::string::npos)
      << message;
  EXPECT_NE(message.find("[N*m per unit creep]"), std::string::npos) << message;
  EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
}

TEST(ScenarioLoader, WrongTypeIsNamed) {
  const std::string message = errorOf(replaced(readFile(kCase1), "mass_kg: 134000", "mass_kg: heavy"));
  EXPECT_NE(message.find("locomotive.mass_kg = 'heavy': is not a number"), std::string::npos) << message;
  const std::string flag = errorOf(replaced(readFile(kCase1), "enabled: true", "enabled: 3"));
  EXPECT_NE(flag.find("control.enabled = '3': is not a boolean"), std::string::npos) << flag;
  const std::string axles = errorOf(replaced(readFile(kCase1), "axles: 6", "axles: 6.5"));
  EXPECT_NE(axles.find("locomotive.axles = '6.5': is not an integer"), std::string::npos) << axles;
}

TEST(ScenarioLoader, MissingRequiredKeyIsNamed) {
  const std::string message = errorOf(replaced(readFile(kCase1), "  duration_s: 10.0             # [s]\n", ""));
  EXPECT_NE(message.find("missing required key 'simulation.duration_s'"), std::string::npos) << message;
}

TEST(ScenarioLoader, BadChoicesAndInconsistenciesAreExplained) {
  const std::string model = errorOf(replaced(readFile(kCase1), "model: single_wheelset", "model: tram"));
  EXPECT_NE(model.find("model = 'tram': is not one of the valid choices: single_wheelset"), std::string::npos) << model;
  const std::string condition = errorOf(replaced(readFile(kCase1), "{from_s: 6.0, condition: wet}", "{from_s: 6.0, condition: ice}"));
  EXPECT_NE(condition.find("friction.schedule[1].condition = 'ice': is not a defined friction condition; defined are: dry, wet"),
            std::string::npos) << condition;
  const std::string order = errorOf(replaced(readFile(kCase1), "{from_s: 8.0, condition: dry}", "{from_s: 5.0, condition: dry}"));
  EXPECT_NE(order.find("friction.schedule[2].from_s = '5.0': must be greater than the previous entry's from_s"),
            std::string::npos) << order;
  const std::string period = errorOf(replaced(readFile(kCase1), "control_period_s: 0.001", "control_period_s: 0.0015"));
  EXPECT_NE(period.find("simulation.control_period_s = '0.0015': must be a whole multiple of simulation.step_s"),
            std::string::npos) << period;
  const std::string target = errorOf(replaced(readFile(kCase1), "values: {dry: 0.07, wet: 0.15}", "values: {dry: 0.07}"));
  EXPECT_NE(target.find("has no target for condition 'wet'"), std::string::npos) << target;
  const std::string notch = errorOf(replaced(readFile(kCase1), "{time_s: 2.0, notch: 8}", "{time_s: 2.0, notch: 9}"));
  EXPECT_NE(notch.find("power_plant.notch_schedule[1].notch = '9': is out of range; expected a finite number in 0 … 8"),
            std::string::npos) << notch;
}

TEST(ScenarioLoader, InvalidYamlIsReportedWithItsLine) {
  const std::string message = errorOf("model: single_wheelset\nsimulation: [unclosed\n");
  EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
}

TEST(ScenarioLoader, ConfigDefinedConditionCanBeScheduledByPosition) {
  std::string text = readFile(kCase1);
  text = replaced(text, "    wet: {mu_s: 0.30, A: 0.38, B_s_per_m: 0.1, kA: 0.29, kS: 0.09}",
                  "    wet: {mu_s: 0.30, A: 0.38, B_s_per_m: 0.1, kA: 0.29, kS: 0.09}\n"
                  "    leaves: {mu_s: 0.10, A: 0.40, B_s_per_m: 0.2, kA: 0.2, kS: 0.05}");
  text = replaced(text, "{from_s: 0.0, condition: dry}", "{from_m: 0.0, condition: dry}");
  text = replaced(text, "{from_s: 6.0, condition: wet}", "{from_m: 30.0, condition: leaves}");
  text = replaced(text, "{from_s: 8.0, condition: dry}", "{from_m: 45.0, condition: dry}");
  text = replaced(text, "values: {dry: 0.07, wet: 0.15}", "values: {dry: 0.07, leaves: 0.05}");
  const Scenario sc = loadScenarioText(text, "position.yaml");
  EXPECT_EQ(sc.friction_schedule.axis(), FrictionSchedule::Axis::Position);
  EXPECT_EQ(sc.friction.get(sc.friction_schedule.conditionAt(0.0, 40.0)).name, "leaves");
}

}  // namespace
}  // namespace locosim

namespace locosim {
namespace {

TEST(ScenarioLoader, ResolvedConfigReloadsToItself) {
  for (const std::string& path : {kCase1, kCase2}) {
    const Scenario first = loadScenario(path);
    const Scenario again = loadScenarioText(first.resolved_config, "resolved.yaml");
    EXPECT_EQ(again.resolved_config, first.resolved_config) << path;
    EXPECT_NE(first.resolved_config.find("mu_s: 0.3"), std::string::npos) << "built-in wet parameters recorded";
  }
}

TEST(ScenarioLoader, DurationMustBeWholeSteps) {
  const std::string message = errorOf(replaced(readFile(kCase1), "duration_s: 10.0 ", "duration_s: 10.0005 "));
  EXPECT_NE(message.find("simulation.duration_s = '10.0005': must be a whole multiple of simulation.step_s"),
            std::string::npos) << message;
}

}  // namespace
}  // namespace locosim
