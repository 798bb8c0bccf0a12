// locosim — the traction-control strategies the supervisor switches between (docs/control.md).
// Owns: the strategy codes recorded in /control/strategy and their names:
//   0 starting  ground speed below the starting speed, radar unreliable: slip from the axle
//               speeds and accelerations against the train's achievable acceleration;
//   1 creep     radar-based creep control on the creep targets (the adhesion strategy);
//   2 safety    radar failed or disagreeing: ground speed estimated from the axle speeds.
#pragma once

#include <string>

namespace locosim {

enum class ControlStrategy { Starting = 0, Creep = 1, Safety = 2 };

inline const char* strategyName(ControlStrategy s) {
  switch (s) {
    case ControlStrategy::Starting: return "starting";
    case ControlStrategy::Creep: return "creep";
    case ControlStrategy::Safety: return "safety";
  }
  return "unknown";
}

/// One switch of strategy: when, from which to which, and why.
struct StrategySwitch {
  double time_s = 0.0;
  ControlStrategy from = ControlStrategy::Creep;
  ControlStrategy to = ControlStrategy::Creep;
  std::string reason;
};

}  // namespace locosim
