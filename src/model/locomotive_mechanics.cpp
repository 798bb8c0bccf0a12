// locosim — choosing the locomotive's mechanics (see locomotive_mechanics.h).
#include "model/locomotive_mechanics.h"

#include "model/planar_mechanics.h"
#include "model/spatial_mechanics.h"

namespace locosim {

std::unique_ptr<LocomotiveMechanics> makeLocomotiveMechanics(const Scenario& scenario) {
  if (scenario.dimensions == ModelDimensions::Spatial) return makeSpatialMechanics(scenario);
  return makePlanarMechanics(scenario);
}

}  // namespace locosim
