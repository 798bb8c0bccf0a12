// locosim — the command-line entry point.
// Owns: the `locosim` command and its subcommands (run, curve, compare, study). Each subcommand lives in
// its own file and sets the exit code.
#include <CLI/CLI.hpp>

#include "cli/compare_command.h"
#include "cli/curve_command.h"
#include "cli/run_command.h"
#include "cli/study_command.h"
#include "core/scenario_runner.h"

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
  }
  return exit_code;
}
