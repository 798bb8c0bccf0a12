// locosim — `locosim run`: one scenario to one HDF5 file.
#pragma once

#include <CLI/CLI.hpp>

namespace locosim {

/// Adds the `run` subcommand to `app`; `exit_code` receives its result.
void addRunCommand(CLI::App& app, int& exit_code);

}  // namespace locosim
