// Tests of the full model's integration schemes (simulation.integrator) against independent
// checks: each scheme's error against a run at one eighth of the step falls with the step at the
// scheme's order (first for semi-implicit Euler, second for Heun), each keeps the static wheel
// loads equal to the weight, Simbody's own integrators stay within the accuracy bar of
// docs/performance.md, and the loader refuses what does not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/scenario_loader.h"
#include "support/scenario_runs.h"

namespace locosim {
namespace {

using test::kConfigs;
using test::runInMemory;

/// Case 1 on the full model for its first 3 s (notch 0 → 8 on dry rail, creep controlled) with
/// the given scheme and step; the control period stays 1 ms, rows at 1 ms.
MemoryResults case1(const std::string& integrator, double step_s) {
  Scenario sc = loadScenario(kConfigs + "case1_locomotive.yaml",
                             {{"simulation.integrator", integrator},
                              {"simulation.step_s", std::to_string(step_s)},
                              {"simulation.control_period_s", "0.001"},
                              {"simulation.duration_s", "3.0"},
                              {"output.sample_period_s", "0.001"}});
  return runInMemory(sc);
}

/// RMS over rows and axles of the creep-force difference, relative to the reference's mean |F|.
double relativeRms(const MemoryResults& run, const MemoryResults& reference, const std::string& path) {
  // Memory results hold every step: compare at the run's instants, every 1 ms.
  const std::vector<double>& t = run.series("/time");
  const std::vector<double>& t_ref = reference.series("/time");
  const double h = t[1] - t[0], h_ref = t_ref[1] - t_ref[0];
  const long long every = std::llround(1e-3 / h), every_ref = std::llround(1e-3 / h_ref);
  double sum = 0.0, scale = 0.0;
  long long n = 0;
  for (int a = 0; a < 6; ++a) {
    const std::vector<double>& x = run.series(path, a);
    const std::vector<double>& y = reference.series(path, a);
    for (std::size_t i = 0, j = 0; i < x.size() && j < y.size(); i += every, j += every_ref, ++n) {
      EXPECT_NEAR(t[i], t_ref[j], 1e-9);
      sum += (x[i] - y[j]) * (x[i] - y[j]);
      scale += std::fabs(y[j]);
    }
  }
  return std::sqrt(sum / n) / (scale / n);
}

TEST(IntegrationScheme, ErrorFallsWithTheStepAtEachSchemesOrder) {
  const MemoryResults reference = case1("heun", 0.125e-3);
  struct Expectation {
    const char* scheme;
    double order;
  };
  for (const Expectation& e : {Expectation{"heun", 2.0}, Expectation{"semi_implicit_euler", 1.0}}) {
    const double coarse = relativeRms(case1(e.scheme, 1e-3), reference, "/axles/creep_force");
    const double fine = relativeRms(case1(e.scheme, 0.5e-3), reference, "/axles/creep_force");
    // The reference itself carries the scheme's error at h/8 (Heun) — the ratio of e(h) to
    // e(h/2) is then 2^p·(1 − 8^−p… ) to first order; allow ±30 % on 2^p.
    const double ratio = coarse / fine;
    std::printf("[%s] creep-force RMS error: %.3e at 1 ms, %.3e at 0.5 ms, ratio %.2f (order %.1f)\n", e.scheme, coarse,
                fine, ratio, std::log2(ratio));
    EXPECT_GT(ratio, 0.7 * std::pow(2.0, e.order)) << e.scheme;
    EXPECT_LT(ratio, 1.3 * std::pow(2.0, e.order)) << e.scheme;
    EXPECT_LT(coarse, 5e-3) << e.scheme << ": the accuracy bar of 0.5 % at the 1 ms step";
  }
}

TEST(IntegrationScheme, SimbodyIntegratorsStayWithinTheAccuracyBar) {
  const MemoryResults reference = case1("heun", 0.125e-3);
  for (const char* scheme : {"rk_merson", "semi_explicit_euler2"}) {
    const double error = relativeRms(case1(scheme, 1e-3), reference, "/axles/creep_force");
    std::printf("[%s] creep-force RMS error at 1 ms: %.3e\n", scheme, error);
    EXPECT_LT(error, 5e-3) << scheme;
  }
}

TEST(IntegrationScheme, EverySchemeKeepsTheStaticWheelLoadsEqualToTheWeight) {
  for (const char* scheme : {"heun", "semi_implicit_euler", "rk_merson", "semi_explicit_euler2"}) {
    Scenario sc = loadScenario(kConfigs + "weight_transfer.yaml",
                               {{"simulation.integrator", scheme}, {"simulation.duration_s", "1.0"}});
    const MemoryResults r = runInMemory(sc);
    // Notch 0 for the first second: the wheel loads carry the locomotive's weight alone.
    const std::size_t last = r.series("/time").size() - 1;
    double total = 0.0;
    for (int w = 0; w < 12; ++w) total += r.series("/wheels/normal_load", w)[last];
    const double weight = sc.locomotive->totalMass_kg() * 9.81;
    std::printf("[%s] total wheel load %.1f N against the weight %.1f N\n", scheme, total, weight);
    EXPECT_NEAR(total / weight, 1.0, 1e-3) << scheme;
  }
}

TEST(IntegrationScheme, LoaderRefusesAnUnknownSchemeAndSchemesTheSingleWheelsetLacks) {
  try {
    loadScenario(kConfigs + "case1_locomotive.yaml", {{"simulation.integrator", "euler"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simulation.integrator"), std::string::npos) << m;
    EXPECT_NE(m.find("semi_implicit_euler"), std::string::npos) << m;
  }
  try {
    loadScenario(kConfigs + "case1_constant_speed.yaml", {{"simulation.integrator", "rk_merson"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simulation.integrator"), std::string::npos) << m;
    EXPECT_NE(m.find("single wheelset"), std::string::npos) << m;
  }
}

TEST(IntegrationScheme, CommandLineOverridesReplaceValuesAndRefuseABadPath) {
  const Scenario sc = loadScenario(kConfigs + "case1_locomotive.yaml",
                                   {{"simulation.step_s", "0.0005"}, {"simulation.integrator", "semi_implicit_euler"}});
  EXPECT_DOUBLE_EQ(sc.simulation.step_s, 0.0005);
  EXPECT_EQ(sc.simulation.integrator, IntegratorChoice::SemiImplicitEuler);
  EXPECT_EQ(sc.simulation.control_every_steps, 2);  // the file's 1 ms control period over the new step
  EXPECT_NE(sc.resolved_config.find("semi_implicit_euler"), std::string::npos);
  try {
    loadScenario(kConfigs + "case1_locomotive.yaml", {{"simulation.step_s.x", "1"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--set simulation.step_s.x=1"), std::string::npos) << m;
    EXPECT_NE(m.find("not a section"), std::string::npos) << m;
  }
  try {
    loadScenario(kConfigs + "case1_locomotive.yaml", {{"simulation.stepsize", "1"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'simulation.stepsize'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace locosim
