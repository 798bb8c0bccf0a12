// locosim — the command-line entry point.
// Owns: the `locosim` command and its subcommands (run, curve, compare, study). Each subcommand lives in
// its own file and sets the exit code. Anything a subcommand lets escape ends here as one line
// `locosim: error: internal: …` and exit code 1, never as an abort.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "cli/compare_command.h"
#include "cli/curve_command.h"
#include "cli/run_command.h"
#include "cli/study_command.h"
#include "core/errors.h"
#include "core/scenario_runner.h"

namespace {
/// A message on one line: line breaks (Simbody's exceptions have several) become spaces.
std::string oneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    const char d = (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    if (d == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += d;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"locosim — heavy-haul locomotive traction and adhesion simulator"};
  app.set_version_flag("--version", locosim::locosimVersion());
  app.require_subcommand(1);
  int exit_code = 0;
  locosim::addRunCommand(app, exit_code);
  locosim::addCurveCommand(app, exit_code);
  locosim::addCompareCommand(app, exit_code);
  locosim::addStudyCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const locosim::ConfigError& e) {
    std::cerr << "locosim: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "locosim: error: internal: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << "locosim: error: internal: an unknown exception\n";
    return 1;
  }
  return exit_code;
}
