// locosim — train composition and the forces that resist its motion.
// Owns: the propulsion resistance of the whole train (modified Davis formula) and the grade
// force. x forward: a resistance is a force against the direction of travel [N].
//   R [N] = 6.4·m + 130·n + 0.14·m·v + (0.046 + 0.0065·(N − 1))·A·v²
//   with m the train mass [t], n its axles, N its vehicles, A the frontal area [m²] and
//   v the speed [km/h] — the metric modified Davis formula (the coefficients come in
//   these units; they are converted here, nowhere else).
//   Grade force F_g = M·g·sin(atan(i)) with i the grade (rise/run, uphill positive).
// Curving resistance (F_cr of 6.21) is zero: the track is straight.
// Near standstill (|v| < 0.01 m/s) R falls linearly to zero, a regularisation of the
// static resistance that keeps the speed from chattering around V = 0.
#pragma once

namespace locosim {

struct TrainComposition {
  double locomotive_mass_kg = 0.0;
  int locomotive_axles = 6;
  int wagons = 0;
  double wagon_mass_kg = 0.0;
  int wagon_axles = 4;
  double frontal_area_m2 = 10.0;

  double totalMass_kg() const { return locomotive_mass_kg + wagons * wagon_mass_kg; }
  int totalAxles() const { return locomotive_axles + wagons * wagon_axles; }
  int vehicles() const { return 1 + wagons; }
};

enum class ResistanceModel { ModifiedDavis, None };

class TrainResistance {
 public:
  TrainResistance() = default;
  TrainResistance(const TrainComposition& train, ResistanceModel model, double grade);

  /// The locomotive's own share of the whole train's Davis resistance (no grade force):
  /// 6.4·m_l + 130·n_l + 0.14·m_l·v + 0.046·A·v².
  static TrainResistance locomotiveShare(const TrainComposition& train, ResistanceModel model);
  /// The wagons' share (no grade force): the whole train's minus the locomotive's, i.e.
  /// 6.4·m_w + 130·n_w + 0.14·m_w·v + 0.0065·(N − 1)·A·v².
  static TrainResistance wagonShare(const TrainComposition& train, ResistanceModel model);

  static constexpr double kStandstillBand_m_s = 0.01;

  /// Propulsion resistance R at speed v [N]; opposes motion, so odd in v, zero at rest.
  double propulsion(double speed_m_s) const;
  /// Grade force along −x [N] (positive uphill).
  double grade() const { return grade_force_N_; }
  /// Everything that opposes traction: R + F_g [N] (F_cr = 0).
  double total(double speed_m_s) const { return propulsion(speed_m_s) + grade_force_N_; }

 private:
  ResistanceModel model_ = ResistanceModel::None;
  double constant_N_ = 0.0;       ///< 6.4·m + 130·n
  double linear_N_per_kmh_ = 0.0; ///< 0.14·m
  double square_N_per_kmh2_ = 0.0;///< (0.046 + 0.0065·(N − 1))·A
  double grade_force_N_ = 0.0;
};

}  // namespace locosim
