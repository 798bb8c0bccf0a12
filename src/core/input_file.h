// locosim — a file a run reads (config, model, drive data), named by what it is.
// Owns: the plain record the loaders fill and the output checks compare targets with.
#pragma once

#include <string>

namespace locosim {

struct InputFile {
  std::string role;  ///< "config file", "model file", "URDF", "induction drive file"
  std::string path;
};

}  // namespace locosim
