// locosim — running a post-processing script from the command line tools.
// Owns: finding a script of scripts/ (the source tree's, known at build time), quoting its
// arguments for the shell, and running it with Debian's /usr/bin/python3 (the interpreter
// that has h5py and matplotlib).
#pragma once

#include <string>
#include <vector>

namespace locosim {

/// True if scripts/`name` and /usr/bin/python3 exist.
bool plotScriptAvailable(const std::string& name);
/// Runs scripts/`name` with `arguments`; returns true on exit status 0.
bool runPlotScript(const std::string& name, const std::vector<std::string>& arguments);

}  // namespace locosim
