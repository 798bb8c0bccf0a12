// locosim — Polach creep force implementation (see polach.h).
#include "contact/polach.h"

#include <cmath>

#include "core/units.h"

namespace locosim {

double polachSmallCreepSlope(const ContactPatch& patch, const PolachFriction& friction) {
  return patch.shear_modulus_Pa * patch.semi_axis_a_m * patch.semi_axis_b_m * patch.kalker_c11 *
         (friction.reduction_kA + friction.reduction_kS) / 2.0;
}

}  // namespace locosim
