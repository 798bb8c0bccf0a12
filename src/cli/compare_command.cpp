// locosim — `locosim compare CONFIG --variants control:drive,… [-o DIR]`.
// Owns: turning one scenario into one run per variant (control configuration and drive set
// in the config text, so each variant is validated and resolved as its own config), running
// the variants in parallel (one thread each), one HDF5 file per variant, and the summary
// table (CSV and Markdown) of the comparison figures; then the comparison plot, if the plot
// script is available. Every file goes through io/output_target.h (checked before the runs,
// written to its own temporary file, renamed when complete). Exit codes: 0 done, 1 a run
// stopped (blow-up, a write error or a full disk), 2 bad input (config, variants, output
// directory or file, size limit), 128 + signal when interrupted (130 SIGINT, 143 SIGTERM,
// 129 SIGHUP), with every variant's temporary file removed.
#include "cli/compare_command.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/output_limits.h"
#include "cli/stop_signals.h"
#include "cli/plot_script.h"
#include "control/traction_controller.h"
#include "core/errors.h"
#include "core/scenario_runner.h"
#include "core/units.h"
#include "io/comparison_metrics.h"
#include "powertrain/drive_table.h"
#include "io/config_node.h"
#include "io/hdf5_result_writer.h"
#include "io/output_target.h"
#include "io/scenario_loader.h"

namespace locosim {
namespace {


struct CompareOptions {
  std::string config;
  std::string variants;
  std::string output_dir = "results";
  CLI::Option* output_option = nullptr;
  double max_output_gb = kDefaultMaxOutputGb;
  bool plot = true;
  int jobs = 0;  // 0: one thread per variant
};

struct Variant {
  std::string configuration, drive, label;
  Scenario scenario;
  std::string output;
  ComparisonFigures figures;
  double wall_s = 0.0;
  std::string error;
  int exit_code = 0;  // of this variant's run: 1 stopped or not written, 2 bad input, 128+ interrupted
};

std::vector<Variant> parseVariants(const std::string& text) {
  std::vector<Variant> variants;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw ConfigError("--variants: '" + item + "' is not control:drive (e.g. bogie:ac_induction)");
    Variant v;
    v.configuration = item.substr(0, colon);
    v.drive = item.substr(colon + 1);
    if (v.configuration != "locomotive" && v.configuration != "bogie" && v.configuration != "axle")
      throw ConfigError("--variants: '" + v.configuration + "' is not a control configuration; valid are: " +
                        tractionControlNames());
    try {
      tractionDriveRefusal(v.drive, {}, 0);  // only asks whether the name is known
    } catch (const std::invalid_argument& e) {
      throw ConfigError("--variants: " + std::string(e.what()));
    }
    v.label = v.configuration + "_" + v.drive;
    variants.push_back(std::move(v));
  }
  if (variants.size() < 2) throw ConfigError("--variants: give at least two variants, e.g. bogie:ac_induction,axle:ac_induction");
  return variants;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void writeSummary(const std::string& base, const std::vector<Variant>& variants, double target_kmh) {
  const int axles = static_cast<int>(variants.front().figures.utilisation.size());
  std::vector<std::string> header = {"variant", "mean_tractive_effort_kN", "traction_phase_s", "time_to_target_s",
                                     "distance_to_target_m", "rail_energy_MJ"};
  for (int a = 1; a <= axles; ++a) header.push_back("utilisation_axle" + std::to_string(a));
  for (int a = 1; a <= axles; ++a) header.push_back("max_creep_axle" + std::to_string(a));
  for (int a = 1; a <= axles; ++a) header.push_back("slip_energy_kJ_axle" + std::to_string(a));
  for (int a = 1; a <= axles; ++a) header.push_back("bogie_torque_share_axle" + std::to_string(a));
  std::vector<std::vector<std::string>> rows;
  for (const Variant& v : variants) {
    const ComparisonFigures& f = v.figures;
    std::vector<std::string> row = {v.label, fixed(f.mean_tractive_effort_N / 1e3, 1), fixed(f.traction_phase_s, 1),
                                    fixed(f.time_to_target_s, 2), fixed(f.distance_to_target_m, 1),
                                    fixed(f.rail_energy_J / 1e6, 2)};
    for (double u : f.utilisation) row.push_back(fixed(u, 4));
    for (double c : f.max_creep) row.push_back(fixed(c, 4));
    for (double e : f.slip_energy_J) row.push_back(fixed(e / 1e3, 1));
    for (double share : f.bogie_torque_share) row.push_back(fixed(share, 4));
    rows.push_back(row);
  }
  std::ostringstream csv, md;
  for (std::size_t i = 0; i < header.size(); ++i) csv << (i ? "," : "") << header[i];
  csv << "\n";
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) csv << (i ? "," : "") << row[i];
    csv << "\n";
  }
  md << "# Comparison: " << std::filesystem::path(base).filename().string() << "\n\n";
  md << "Traction phase: from the first row with notch > 0 until the target speed ("
     << (std::isfinite(target_kmh) ? fixed(target_kmh, 1) + " km/h" : std::string("none: to the end")) << ").\n"
     << "Utilisation: mean of μ/μ_max per axle over the traction phase, μ_max at the axle's own live load. "
     << "Slip energy: ∫F·w dt per axle over the run (wear indicator). Rail energy: ∫F_total·V dt. "
     << "Bogie torque share: the axle's mean torque over the traction phase divided by the sum of its bogie's "
     << "(1/3 = equal sharing).\n\n";
  md << "| variant | mean TE [kN] | time to target [s] | distance to target [m] | rail energy [MJ] |\n|---|---|---|---|---|\n";
  for (const auto& row : rows) md << "| " << row[0] << " | " << row[1] << " | " << row[3] << " | " << row[4] << " | " << row[5] << " |\n";
  auto perAxle = [&](const char* title, std::size_t first) {
    md << "\n| " << title << " |";
    for (int a = 1; a <= axles; ++a) md << " axle " << a << " |";
    md << "\n|---|";
    for (int a = 0; a < axles; ++a) md << "---|";
    md << "\n";
    for (const auto& row : rows) {
      md << "| " << row[0] << " |";
      for (int a = 0; a < axles; ++a) md << " " << row[first + a] << " |";
      md << "\n";
    }
  };
  perAxle("utilisation μ/μ_max", 6);
  perAxle("max creep", 6 + axles);
  perAxle("slip energy [kJ]", 6 + 2 * axles);
  perAxle("share of the bogie's torque", 6 + 3 * axles);
  // Both files complete before either is published.
  OutputFile csv_file(base + "_summary.csv"), md_file(base + "_summary.md");
  csv_file.writeText(csv.str());
  md_file.writeText(md.str());
  csv_file.commit();
  md_file.commit();
}

int compareCommand(const CompareOptions& options) {
  std::vector<Variant> variants;
  std::string stem;
  try {
    if (!std::filesystem::exists(options.config)) throw ConfigError(options.config + ": no such config file");
    variants = parseVariants(options.variants);
    for (std::size_t i = 0; i < variants.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (variants[i].label == variants[j].label)
          throw ConfigError("--variants: " + variants[i].configuration + ":" + variants[i].drive + " is given twice");
    loadScenario(options.config);  // the file as written: errors point at its own lines
    const std::string text = readFile(options.config);
    stem = std::filesystem::path(options.config).stem().string();
    for (Variant& v : variants) {
      YAML::Node root;
      try {
        root = YAML::Load(text);
      } catch (const YAML::Exception&) {
        loadScenario(options.config);  // reports the syntax error with its place
        throw;
      }
      root["control"]["configuration"] = v.configuration;
      root["power_plant"]["drive"] = v.drive;
      YAML::Emitter out;
      out << root;
      try {
        v.scenario = loadScenarioText(out.c_str(), options.config);
      } catch (const ConfigError& e) {
        throw ConfigError("variant " + v.configuration + ":" + v.drive + ": " + e.what());
      }
      v.scenario.name = stem + "_" + v.label;
      v.output = (std::filesystem::path(options.output_dir) / (v.scenario.name + ".h5")).string();
    }
    // The output directory and every file written into it, before anything runs.
    const bool default_dir = options.output_option->count() == 0;
    checkOutputDirectory(options.output_dir, default_dir ? MissingDirectory::Create : MissingDirectory::Refuse);
    std::vector<InputFile> inputs = variants.front().scenario.input_files;
    inputs.push_back({"config file", options.config});
    for (const Variant& v : variants) {
      inputs.insert(inputs.end(), v.scenario.input_files.begin(), v.scenario.input_files.end());
      checkOutputTarget(v.output, inputs);
    }
    const std::string base = (std::filesystem::path(options.output_dir) / stem).string();
    for (const char* suffix : {"_summary.csv", "_summary.md", "_comparison.png"}) checkOutputTarget(base + suffix, inputs);
  } catch (const ConfigError& e) {
    std::cerr << "locosim: error: " << e.what() << "\n";
    return 2;
  }

  const std::size_t jobs = options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : variants.size();
  std::printf("comparing %zu variants of %s, %zu at a time, on %u cores\n", variants.size(), options.config.c_str(),
              jobs, std::thread::hardware_concurrency());
  std::fflush(stdout);
  const std::atomic<bool>& stop = installStopSignals();
  const auto start = std::chrono::steady_clock::now();
  auto runVariant = [&](Variant& v) {
    const auto begin = std::chrono::steady_clock::now();
    try {
      if (stopRequested()) throw RunCancelled("not started");
      Hdf5ResultWriter writer(v.output);
      limitResultSize(writer, v.scenario, options.max_output_gb);
      ComparisonMetrics metrics(writer, v.scenario.target_speed_m_s);
      RunMonitor monitor;
      monitor.cancel = &stop;
      runScenario(v.scenario, metrics, monitor);
      v.figures = metrics.figures();
    } catch (const RunCancelled& e) {
      v.error = e.what();
      v.exit_code = stopExitCode();
    } catch (const ConfigError& e) {
      v.error = e.what();
      v.exit_code = 2;
    } catch (const OutputError& e) {
      v.error = e.what();
      v.exit_code = -1;  // reported as "locosim: error: writing …", exit 1
    } catch (const std::exception& e) {
      v.error = oneLine(e.what());
      v.exit_code = 1;
    }
    v.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  // A pool of `jobs` threads, each taking the next variant not yet started.
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  for (std::size_t j = 0; j < std::min(jobs, variants.size()); ++j)
    threads.emplace_back([&] {
      for (std::size_t i = next++; i < variants.size(); i = next++) runVariant(variants[i]);
    });
  for (auto& thread : threads) thread.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double sum = 0.0;
  if (stopRequested()) {
    std::cerr << "locosim: comparison interrupted (" << signalName(stopSignal()) << "); the variants that had not finished left no file\n";
    return stopExitCode();
  }
  int exit_code = 0;
  for (const Variant& v : variants) {
    sum += v.wall_s;
    if (v.exit_code == -1) {
      std::cerr << "locosim: error: " << v.error << "\n";
      exit_code = std::max(exit_code, 1);
    } else if (v.exit_code == 2) {
      std::cerr << "locosim: error: variant " << v.label << ": " << v.error << "\n";
      exit_code = 2;
    } else if (v.exit_code != 0) {
      std::cerr << "locosim: variant " << v.label << " stopped: " << v.error << "\n";
      exit_code = std::max(exit_code, 1);
    } else {
      std::printf("  %-34s %.3f s wall -> %s\n", v.label.c_str(), v.wall_s, v.output.c_str());
    }
  }
  if (exit_code) {
    Hdf5ResultWriter::exitIfFileAbandoned(exit_code);
    return exit_code;
  }
  const std::string base = (std::filesystem::path(options.output_dir) / stem).string();
  try {
    writeSummary(base, variants, mpsToKmh(variants.front().scenario.target_speed_m_s));
  } catch (const OutputError& e) {
    std::cerr << "locosim: error: " << e.what() << "\n";
    return 1;
  }
  std::printf("all variants in %.3f s wall (sum of the variants' own wall times %.3f s): %s_summary.csv, %s_summary.md\n",
              wall, sum, base.c_str(), base.c_str());
  std::fflush(stdout);  // our lines before the script's
  if (options.plot && plotScriptAvailable("plot_comparison.py")) {
    std::vector<std::string> arguments;
    for (const Variant& v : variants) arguments.push_back(v.output);
    arguments.insert(arguments.end(), {"-o", base + "_comparison.png"});
    if (!runPlotScript("plot_comparison.py", arguments))
      std::cerr << "locosim: the comparison plot failed (results are complete)\n";
  }
  return 0;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Run one scenario under several traction-control variants in parallel (one thread each) and\n"
      "write one HDF5 file per variant, a summary table (CSV and Markdown) and a comparison plot.");
  compare->add_option("CONFIG", options->config, "scenario config file (model: locomotive)")->required();
  compare->add_option("--variants", options->variants,
                      "comma-separated control:drive pairs, control in {locomotive, bogie, axle}, drive in\n"
                      "{" + tractionDriveNames() + "},\n"
                      "e.g. locomotive:dc_series_parallel,bogie:ac_induction,axle:ac_induction")
      ->required();
  options->output_option = compare->add_option(
      "-o,--output-dir", options->output_dir,
      "directory for the results (default: results, created if missing; a directory given here is\n"
      "created if its parent exists)");
  compare->add_option("--max-output-gb", options->max_output_gb,
                      "refuse a variant whose results would exceed this size [GB] (default " +
                          ConfigNode::numberText(kDefaultMaxOutputGb) + ")")
      ->check(CLI::PositiveNumber);
  compare->add_flag("!--no-plot", options->plot, "do not draw the comparison plot");
  compare->add_option("-j,--jobs", options->jobs, "variants run at a time (default: all at once, one thread each)")
      ->check(CLI::Range(1, 64));
  compare->callback([options, &exit_code]() { exit_code = compareCommand(*options); });
}

}  // namespace locosim
