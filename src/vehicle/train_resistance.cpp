// locosim — train resistance (see train_resistance.h).
#include "vehicle/train_resistance.h"

#include <algorithm>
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

TrainResistance TrainResistance::locomotiveShare(const TrainComposition& train, ResistanceModel model) {
  TrainComposition alone = train;
  alone.wagons = 0;
  return TrainResistance(alone, model, 0.0);
}

TrainResistance TrainResistance::wagonShare(const TrainComposition& train, ResistanceModel model) {
  TrainResistance whole(train, model, 0.0);
  const TrainResistance loco = locomotiveShare(train, model);
  whole.constant_N_ -= loco.constant_N_;
  whole.linear_N_per_kmh_ -= loco.linear_N_per_kmh_;
  whole.square_N_per_kmh2_ -= loco.square_N_per_kmh2_;
  return whole;
}

double TrainResistance::propulsion(double speed_m_s) const {
  if (model_ == ResistanceModel::None) return 0.0;
  const double speed = std::fabs(speed_m_s);
  // Below kStandstillBand the resistance falls linearly to zero: the constant Davis term
  // would otherwise flip sign with V and make the speed chatter around standstill.
  const double v_kmh = mpsToKmh(std::max(speed, kStandstillBand_m_s));
  double magnitude = constant_N_ + linear_N_per_kmh_ * v_kmh + square_N_per_kmh2_ * v_kmh * v_kmh;
  if (speed < kStandstillBand_m_s) magnitude *= speed / kStandstillBand_m_s;
  return speed_m_s >= 0.0 ? magnitude : -magnitude;
}

}  // namespace locosim
