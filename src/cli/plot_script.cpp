// locosim — running post-processing scripts (see plot_script.h).
#include "cli/plot_script.h"

#include <cstdlib>
#include <filesystem>

#ifndef LOCOSIM_SCRIPTS_DIR
#define LOCOSIM_SCRIPTS_DIR ""
#endif

namespace locosim {
namespace {

/// 'text' for the POSIX shell, with embedded single quotes closed, escaped and reopened.
std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string scriptPath(const std::string& name) { return std::string(LOCOSIM_SCRIPTS_DIR) + "/" + name; }

}  // namespace

bool plotScriptAvailable(const std::string& name) {
  return std::filesystem::exists(scriptPath(name)) && std::filesystem::exists("/usr/bin/python3");
}

bool runPlotScript(const std::string& name, const std::vector<std::string>& arguments) {
  std::string command = "/usr/bin/python3 " + shellQuote(scriptPath(name));
  for (const std::string& argument : arguments) command += " " + shellQuote(argument);
  return std::system(command.c_str()) == 0;
}

}  // namespace locosim
