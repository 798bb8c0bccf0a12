// locosim — Polach creep force implementation (see polach.h).
#include "contact/polach.h"

#include <cmath>

#include "core/units.h"

namespace locosim {

double polachFrictionCoefficient(const PolachFriction& friction, double slip_velocity_m_s) {
  const double decay = std::exp(-friction.decay_B_s_per_m * std::fabs(slip_velocity_m_s));
  return friction.mu_static * ((1.0 - friction.ratio_A) * decay + friction.ratio_A);
}

double polachCreepForce(double normal_load_N, double creep, double slip_velocity_m_s,
                        const ContactPatch& patch, const PolachFriction& friction) {
  if (!(normal_load_N > 0.0) || creep == 0.0) return 0.0;  // lifted wheel or pure rolling
  const double mu = polachFrictionCoefficient(friction, slip_velocity_m_s);
  if (!(mu > 0.0)) return 0.0;
  // Gradient of tangential stress in the contact area, ε (6.17).
  const double epsilon = patch.shear_modulus_Pa * kPi * patch.semi_axis_a_m * patch.semi_axis_b_m *
                         patch.kalker_c11 * std::fabs(creep) / (4.0 * normal_load_N * mu);
  const double kA_eps = friction.reduction_kA * epsilon;
  const double magnitude = (2.0 * normal_load_N * mu / kPi) *
                           (kA_eps / (1.0 + kA_eps * kA_eps) + std::atan(friction.reduction_kS * epsilon));
  return creep > 0.0 ? magnitude : -magnitude;
}

double polachSmallCreepSlope(const ContactPatch& patch, const PolachFriction& friction) {
  return patch.shear_modulus_Pa * patch.semi_axis_a_m * patch.semi_axis_b_m * patch.kalker_c11 *
         (friction.reduction_kA + friction.reduction_kS) / 2.0;
}

}  // namespace locosim
