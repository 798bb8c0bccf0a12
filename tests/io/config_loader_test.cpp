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

// The drive sections: the induction data from the drive file the config names, the DC
// connection and its pairs, and the errors for each.
const std::string kComparison = std::string(LOCOSIM_SOURCE_DIR) + "/configs/acceleration_comparison.yaml";

std::string comparisonErrorOf(const std::string& text) {
  try {
    loadScenarioText(text, kComparison);  // relative model and drive files resolve as for the file
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, DriveSectionsOfTheAccelerationComparison) {
  const Scenario sc = loadScenario(kComparison);
  EXPECT_EQ(sc.drive.name, "ac_induction");
  const InductionDriveParameters& in = sc.drive.induction;
  EXPECT_EQ(in.motor.pole_pairs, 2);
  EXPECT_DOUBLE_EQ(in.motor.rotor_resistance_ohm, 0.094);
  EXPECT_DOUBLE_EQ(in.max_phase_voltage_V, 1310.0);
  EXPECT_DOUBLE_EQ(in.gear_ratio, 85.0 / 16.0);
  EXPECT_EQ(in.frequency_reference, FrequencyReference::Mean);
  EXPECT_NE(in.data_file_text.find("max_current_A: 450"), std::string::npos) << "the drive file's text is kept";
  EXPECT_EQ(sc.drive.dc.connection, DcConnection::Parallel);
  EXPECT_DOUBLE_EQ(sc.drive.motor_torque_limit_Nm, 53350.0);

  const std::string text = readFile(kComparison);
  const Scenario pairs = loadScenarioText(
      replaced(replaced(text, "    excitation_lag_s: 0.3 ", "    excitation_lag_s: 0.3\n    connection: series_pairs\n"
                                                            "    pairs: [[1, 4], [2, 5], [3, 6]]\n    max_motor_current_A: 1200\n   "),
               "  configuration: axle ", "  configuration: locomotive "),
      kComparison);
  EXPECT_EQ(pairs.drive.dc.connection, DcConnection::SeriesPairs);
  ASSERT_EQ(pairs.drive.dc.pairs.size(), 3u);
  EXPECT_EQ(pairs.drive.dc.pairs[0][0], 0);
  EXPECT_EQ(pairs.drive.dc.pairs[0][1], 3);
  EXPECT_EQ(pairs.drive.dc.pairs[2][1], 5);
  EXPECT_DOUBLE_EQ(pairs.drive.dc.max_motor_current_A, 1200.0);
  const Scenario fastest =
      loadScenarioText(replaced(text, "frequency_reference: mean ", "frequency_reference: fastest "), kComparison);
  EXPECT_EQ(fastest.drive.induction.frequency_reference, FrequencyReference::Fastest);
}

TEST(ScenarioLoader, DriveErrorsNameTheKey) {
  const std::string text = readFile(kComparison);
  std::string message = comparisonErrorOf(replaced(text, "  drive: ac_induction ", "  drive: ac_inverter "));
  EXPECT_NE(message.find("power_plant.drive = 'ac_inverter': was renamed: the equal-torque idealisation is "
                         "ac_torque_source"), std::string::npos) << message;
  message = comparisonErrorOf(replaced(text, "  drive: ac_induction ", "  drive: induction "));
  EXPECT_NE(message.find("is not one of the valid choices: ac_torque_source, ac_induction, dc_series_parallel"), std::string::npos)
      << message;
  message = comparisonErrorOf(replaced(text, "frequency_reference: mean ", "frequency_reference: median "));
  EXPECT_NE(message.find("power_plant.induction_drive.frequency_reference = 'median'"), std::string::npos) << message;
  message = comparisonErrorOf(replaced(text, "file: ../models/ac_induction_drive.yaml", "file: ../models/none.yaml"));
  EXPECT_NE(message.find("power_plant.induction_drive.file = '../models/none.yaml': names no file"), std::string::npos)
      << message;
  message = comparisonErrorOf(replaced(text, "    excitation_lag_s: 0.3 ",
                                       "    excitation_lag_s: 0.3\n    pairs: [[1, 2], [1, 3], [5, 6]]\n   "));
  EXPECT_NE(message.find("power_plant.dc_drive.pairs"), std::string::npos) << message;
  EXPECT_NE(message.find("must be three pairs that name each axle 1…6 once"), std::string::npos) << message;
  message = comparisonErrorOf(replaced(text, "    excitation_lag_s: 0.3 ",
                                       "    excitation_lag_s: 0.3\n    pairs: [[1, 2, 3], [4, 5, 6]]\n   "));
  EXPECT_NE(message.find("power_plant.dc_drive.pairs[0] = [1, 2, 3]: expected a list of lists of 2 numbers"),
            std::string::npos) << message;
  message = comparisonErrorOf(replaced(text, "  configuration: axle ", "  configuration: bogie ").replace(
      text.find("  drive: ac_induction "), std::string("  drive: ac_induction ").size(), "  drive: dc_series_parallel "));
  EXPECT_NE(message.find("control.configuration = 'bogie': cannot be driven by power_plant.drive = dc_series_parallel"),
            std::string::npos) << message;
}

TEST(ScenarioLoader, ResolvedConfigWithDrivesReloadsToItself) {
  const Scenario first = loadScenario(kComparison);
  const Scenario again = loadScenarioText(first.resolved_config, kComparison);
  EXPECT_EQ(again.resolved_config, first.resolved_config);
  EXPECT_NE(first.resolved_config.find("frequency_reference: mean"), std::string::npos);
}

}  // namespace
}  // namespace locosim
