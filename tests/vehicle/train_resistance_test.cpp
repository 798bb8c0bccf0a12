// Tests of the modified Davis resistance and the grade force.
#include <gtest/gtest.h>

#include <cmath>

#include "vehicle/train_resistance.h"

namespace locosim {
namespace {

TrainComposition referenceTrain() {
  TrainComposition train;
  train.locomotive_mass_kg = 134000.0;
  train.locomotive_axles = 6;
  train.wagons = 30;
  train.wagon_mass_kg = 120000.0;
  train.wagon_axles = 4;
  train.frontal_area_m2 = 10.0;
  return train;
}

TEST(TrainComposition, CountsMassAxlesVehicles) {
  const TrainComposition train = referenceTrain();
  EXPECT_DOUBLE_EQ(train.totalMass_kg(), 3734000.0);
  EXPECT_EQ(train.totalAxles(), 126);
  EXPECT_EQ(train.vehicles(), 31);
}

TEST(TrainResistance, ModifiedDavisAtKnownSpeeds) {
  const TrainResistance resistance(referenceTrain(), ResistanceModel::ModifiedDavis, 0.0);
  // By hand: m = 3734 t, n = 126, N = 31, A = 10 m².
  // 6.4·3734 + 130·126 = 23 897.6 + 16 380 = 40 277.6 N
  // at 36 km/h: + 0.14·3734·36 = 18 819.36 N, + (0.046 + 0.0065·30)·10·36² = 3 123.36 N
  EXPECT_NEAR(resistance.propulsion(10.0), 40277.6 + 18819.36 + 3123.36, 1e-6);
  EXPECT_EQ(resistance.propulsion(0.0), 0.0);
  EXPECT_DOUBLE_EQ(resistance.propulsion(-10.0), -resistance.propulsion(10.0));  // opposes motion
  EXPECT_EQ(TrainResistance(referenceTrain(), ResistanceModel::None, 0.0).propulsion(10.0), 0.0);
}

TEST(TrainResistance, GradeForceIsWeightComponent) {
  const TrainResistance uphill(referenceTrain(), ResistanceModel::None, 0.01);
  EXPECT_NEAR(uphill.grade(), 3734000.0 * 9.81 * std::sin(std::atan(0.01)), 1e-6);
  EXPECT_NEAR(uphill.total(5.0), uphill.grade(), 1e-9);
  const TrainResistance downhill(referenceTrain(), ResistanceModel::None, -0.01);
  EXPECT_DOUBLE_EQ(downhill.grade(), -uphill.grade());
}

}  // namespace
}  // namespace locosim
