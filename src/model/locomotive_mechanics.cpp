// locosim — choosing the locomotive's mechanics (see locomotive_mechanics.h).
#include "model/locomotive_mechanics.h"

#include "model/planar_mechanics.h"

namespace locosim {

std::unique_ptr<LocomotiveMechanics> makeLocomotiveMechanics(const Scenario& scenario) {
  switch (scenario.dimensions) {
    case ModelDimensions::Spatial:
    case ModelDimensions::Planar:
      break;
  }
  return makePlanarMechanics(scenario);
}

}  // namespace locosim
