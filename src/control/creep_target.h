// locosim — the creep (slip) target s_opt the slip controller holds.
// Owns the three target rules of the reference studies (SPEC §7):
//   constant               one value;
//   per_condition          one value per friction condition (Case 1: 0.07 dry, 0.15 wet),
//                          as if the driver or the adhesion system knows the rail state;
//   speed_dependent_optimum  a fixed value up to a speed, above it the creep in
//                          {0, step, …, max} that maximises the Polach force of a named
//                          condition at that speed (Case 2, Fig 6.26).
#pragma once

#include <vector>

#include "contact/polach.h"

namespace locosim {

class CreepTarget {
 public:
  enum class Rule { Constant, PerCondition, SpeedDependentOptimum };

  static CreepTarget constant(double value);
  /// `values[i]` is the target under friction condition i.
  static CreepTarget perCondition(std::vector<double> values);
  /// Below or at `low_speed_limit_m_s`: `low_speed_value`; above: best grid creep of the
  /// Polach curve for (`normal_load_N`, `patch`, `friction`) at the current speed.
  static CreepTarget speedDependentOptimum(double low_speed_value, double low_speed_limit_m_s,
                                           double grid_step, double grid_max, double normal_load_N,
                                           const ContactPatch& patch, const PolachFriction& friction);

  /// Target at ground speed `speed_m_s` under friction condition `condition` [-].
  double at(double speed_m_s, int condition);
  Rule rule() const { return rule_; }

 private:
  Rule rule_ = Rule::Constant;
  double value_ = 0.0;
  std::vector<double> per_condition_;
  // speed-dependent optimum
  double limit_m_s_ = 0.0, grid_step_ = 0.01, grid_max_ = 1.0, normal_load_N_ = 0.0;
  ContactPatch patch_;
  PolachFriction friction_;
  long long cached_speed_key_ = -1;
  double cached_value_ = 0.0;
};

}  // namespace locosim
