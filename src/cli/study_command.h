// locosim — `locosim study`: quasi-static studies (the adhesion curves of Fig 6.4).
#pragma once

#include <CLI/CLI.hpp>

namespace locosim {

/// Adds the `study` subcommand to `app`; `exit_code` receives its result.
void addStudyCommand(CLI::App& app, int& exit_code);

}  // namespace locosim
