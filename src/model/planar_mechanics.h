// locosim — the planar mechanics of the full locomotive (locomotive_model.dimensions: planar).
// Owns: the Simbody system in which the carbody, the two bogie frames and the six wheelsets are
// each mobilised in the x–z plane (longitudinal, vertical, pitch; pitch is the spin for a
// wheelset) relative to Ground, the trailing-train body on a slider along x, the force element
// of model/locomotive_forces.h, the per-body and per-suspension-element outputs. Gravity is
// tilted by the scenario's grade, so Ground's x runs along the (straight) track.
// Frame: x forward (towards axle 1), y left, z up; origin at rail level.
#pragma once

#include "model/locomotive_mechanics.h"

namespace locosim {

std::unique_ptr<LocomotiveMechanics> makePlanarMechanics(const Scenario& scenario);

}  // namespace locosim
