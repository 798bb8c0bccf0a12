// locosim — `locosim compare`: one scenario under several traction-control variants.
#pragma once

#include <CLI/CLI.hpp>

namespace locosim {

/// Adds the `compare` subcommand to `app`; `exit_code` receives its result.
void addCompareCommand(CLI::App& app, int& exit_code);

}  // namespace locosim
