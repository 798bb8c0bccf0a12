// locosim — `locosim curve`: a Polach adhesion curve as CSV.
#pragma once

#include <CLI/CLI.hpp>

namespace locosim {

/// Adds the `curve` subcommand to `app`; `exit_code` receives its result.
void addCurveCommand(CLI::App& app, int& exit_code);

}  // namespace locosim
