// locosim — train resistance (see train_resistance.h).
#include "vehicle/train_resistance.h"

#include <cmath>

#include "core/units.h"

namespace locosim {

TrainResistance::TrainResistance(const TrainComposition& train, ResistanceModel model, double grade)
    : model_(model) {
  const double mass_t = train.totalMass_kg() / 1000.0;
  if (model_ == ResistanceModel::ModifiedDavis) {
    constant_N_ = 6.4 * mass_t + 130.0 * train.totalAxles();
    linear_N_per_kmh_ = 0.14 * mass_t;
    square_N_per_kmh2_ = (0.046 + 0.0065 * (train.vehicles() - 1)) * train.frontal_area_m2;
  }
  grade_force_N_ = train.totalMass_kg() * kGravity * std::sin(std::atan(grade));
}

double TrainResistance::propulsion(double speed_m_s) const {
  if (model_ == ResistanceModel::None || speed_m_s == 0.0) return 0.0;
  const double v_kmh = mpsToKmh(std::fabs(speed_m_s));
  const double magnitude = constant_N_ + linear_N_per_kmh_ * v_kmh + square_N_per_kmh2_ * v_kmh * v_kmh;
  return speed_m_s > 0.0 ? magnitude : -magnitude;
}

}  // namespace locosim
