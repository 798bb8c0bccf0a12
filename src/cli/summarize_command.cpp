// locosim — `locosim summarize FILE.h5 … [-o OUT.csv] [--baseline FILE_OR_INDEX] [--markdown OUT.md]`,
// and `locosim summarize SWEEP_DIR` (a sweep's one table, studies/sweep_table.h).
// Owns: reading the result files (io/run_summary_table.h), choosing the baseline (a file given, by
// its path, or its position 1…n among them), and writing the table: CSV to -o (default: standard
// output), Markdown to --markdown, each through io/output_target.h (checked before anything is
// written, never one of the result files, renamed when complete). Exit codes: 0 done, 1 a summary
// could not be written, 2 bad input (a missing, non-HDF5 or non-locosim file, a file without
// /summary, a bad baseline or output target).
#include "cli/summarize_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/output_target.h"
#include "io/run_summary_table.h"
#include "studies/sweep_directory.h"
#include "studies/sweep_table.h"

namespace locosim {
namespace {

struct SummarizeOptions {
  std::vector<std::string> files;
  std::string output;
  std::string markdown;
  std::string baseline;
};

std::size_t baselineRow(const std::string& text, const std::vector<std::string>& files) {
  std::error_code error;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files[i] == text) return i;
    if (std::filesystem::exists(text, error) && std::filesystem::equivalent(files[i], text, error)) return i;
  }
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits && text.size() < 10) {
    const std::size_t index = std::stoul(text);
    if (index >= 1 && index <= files.size()) return index - 1;
    throw ConfigError("--baseline " + text + ": there are " + std::to_string(files.size()) +
                      " result files; expected a position 1…" + std::to_string(files.size()) + " or one of the files");
  }
  throw ConfigError("--baseline " + text + ": not one of the result files given, nor a position 1…" +
                    std::to_string(files.size()));
}

int summarizeCommand(const SummarizeOptions& options) {
  RunSummaryTable table;
  std::vector<std::pair<std::string, std::string>> header;
  std::string title;
  std::vector<InputFile> inputs;
  try {
    std::error_code error;
    if (std::filesystem::is_directory(options.files.front(), error)) {
      // A sweep's directory: the sweep's one table (studies/sweep_table.h).
      const SweepDirectory directory(options.files.front());
      if (options.files.size() != 1)
        throw ConfigError(options.files.front() + ": a sweep directory is summarized alone; give it without other files");
      if (!options.baseline.empty()) throw ConfigError("--baseline: not for a sweep directory (its table has a row per point)");
      const SweepPlan plan = directory.readPlan();
      SweepTable sweep = buildSweepTable(plan, directory, directory.statuses(plan));
      table = std::move(sweep.table);
      header = std::move(sweep.header);
      title = "Sweep " + plan.name;
      inputs.push_back({"sweep plan", directory.planFile()});
    } else {
      std::vector<RunRecord> records;
      for (const std::string& file : options.files) {
        records.push_back(readRunRecord(file));
        inputs.push_back({"result file", file});
      }
      std::optional<std::size_t> baseline;
      if (!options.baseline.empty()) baseline = baselineRow(options.baseline, options.files);
      table = buildRunSummaryTable(records, baseline);
      header = summaryProvenance(options.files);
      title = "Summary of " + std::to_string(options.files.size()) + " runs";
    }
    if (!options.output.empty()) checkOutputTarget(options.output, inputs, MissingDirectory::Refuse, "-o");
    if (!options.markdown.empty()) checkOutputTarget(options.markdown, inputs, MissingDirectory::Refuse, "--markdown");
    if (!options.output.empty() && options.output == options.markdown)
      throw ConfigError("-o and --markdown name the same file " + options.output);
  } catch (const ConfigError& e) {
    std::cerr << "locosim: error: " << oneLine(e.what()) << "\n";
    return 2;
  }
  const std::string csv = summaryCsv(table, header);
  try {
    std::unique_ptr<OutputFile> csv_file, md_file;
    if (!options.output.empty()) {
      csv_file = std::make_unique<OutputFile>(options.output);
      csv_file->writeText(csv);
    }
    if (!options.markdown.empty()) {
      md_file = std::make_unique<OutputFile>(options.markdown);
      md_file->writeText(summaryMarkdown(table, title, header));
    }
    if (csv_file) csv_file->commit();
    if (md_file) md_file->commit();
  } catch (const OutputError& e) {
    std::cerr << "locosim: error: " << e.what() << "\n";
    return 1;
  }
  if (options.output.empty()) std::cout << csv << std::flush;
  return 0;
}

}  // namespace

void addSummarizeCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SummarizeOptions>();
  CLI::App* summarize = app.add_subcommand(
      "summarize",
      "One table over result files: a row per file with its scenario, the config values that differ\n"
      "between the files and the figures of its /summary (CSV, and Markdown with --markdown).");
  summarize->add_option("FILE", options->files,
                        "result files (HDF5, written by locosim run or compare), or one sweep directory\n"
                        "(locosim sweep -o DIR: a row per point, its swept values and figures)")
      ->required();
  summarize->add_option("-o,--output", options->output, "CSV file to write (default: standard output)");
  summarize->add_option("--markdown", options->markdown, "also write the table as Markdown to this file");
  summarize->add_option("--baseline", options->baseline,
                        "a result file given (its path, or its position 1…n): adds delta_<figure> columns,\n"
                        "value − the baseline's value");
  summarize->callback([options, &exit_code]() { exit_code = summarizeCommand(*options); });
}

}  // namespace locosim
