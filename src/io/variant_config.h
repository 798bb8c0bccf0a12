// locosim — one traction-control variant of a scenario config, as `locosim compare` runs it.
// Owns: the config text with control.configuration and power_plant.drive replaced, loaded and
// validated as a config of its own (so a variant's errors name the variant's own values).
#pragma once

#include <string>

#include "core/scenario.h"

namespace locosim {

/// `config_text` (the YAML of the file at `config_path`) with control.configuration =
/// `configuration` and power_plant.drive = `drive`, loaded as a scenario; relative file keys
/// resolve against `config_path`. Throws ConfigError (YAML syntax or a value of the variant).
Scenario loadVariantScenario(const std::string& config_text, const std::string& config_path,
                             const std::string& configuration, const std::string& drive);

}  // namespace locosim
