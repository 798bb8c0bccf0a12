// locosim — `locosim sweep`: a study of many runs from one sweep file, on the local cores or
// as a Slurm job array.
#pragma once

#include <CLI/CLI.hpp>

namespace locosim {

/// Adds the `sweep` subcommand to `app`; `exit_code` receives its result.
void addSweepCommand(CLI::App& app, int& exit_code);

}  // namespace locosim
