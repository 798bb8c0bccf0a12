// locosim — a config's traction-control variant (see variant_config.h).
#include "io/variant_config.h"

#include <yaml-cpp/yaml.h>

#include "io/scenario_loader.h"

namespace locosim {

Scenario loadVariantScenario(const std::string& config_text, const std::string& config_path,
                             const std::string& configuration, const std::string& drive) {
  YAML::Node root;
  try {
    root = YAML::Load(config_text);
  } catch (const YAML::Exception&) {
    loadScenarioText(config_text, config_path);  // reports the syntax error with its place
    throw;
  }
  root["control"]["configuration"] = configuration;
  root["power_plant"]["drive"] = drive;
  YAML::Emitter out;
  out << root;
  return loadScenarioText(out.c_str(), config_path);
}

}  // namespace locosim
