// locosim — creep target rules (see creep_target.h).
#include "control/creep_target.h"

#include <cmath>

#include "contact/adhesion_limit.h"

namespace locosim {

namespace {
/// The grid optimum is re-evaluated when the speed moves by this much [m/s].
constexpr double kSpeedResolution_m_s = 0.05;
}  // namespace

CreepTarget CreepTarget::constant(double value) {
  CreepTarget target;
  target.rule_ = Rule::Constant;
  target.value_ = value;
  return target;
}

CreepTarget CreepTarget::perCondition(std::vector<double> values) {
  CreepTarget target;
  target.rule_ = Rule::PerCondition;
  target.per_condition_ = std::move(values);
  return target;
}

CreepTarget CreepTarget::speedDependentOptimum(double low_speed_value, double low_speed_limit_m_s,
                                               double grid_step, double grid_max, double normal_load_N,
                                               const ContactPatch& patch, const PolachFriction& friction) {
  CreepTarget target;
  target.rule_ = Rule::SpeedDependentOptimum;
  target.value_ = low_speed_value;
  target.limit_m_s_ = low_speed_limit_m_s;
  target.grid_step_ = grid_step;
  target.grid_max_ = grid_max;
  target.normal_load_N_ = normal_load_N;
  target.patch_ = patch;
  target.friction_ = friction;
  return target;
}

double CreepTarget::at(double speed_m_s, int condition) {
  switch (rule_) {
    case Rule::Constant:
      return value_;
    case Rule::PerCondition:
      return per_condition_.at(condition);
    case Rule::SpeedDependentOptimum: {
      const double speed = std::fabs(speed_m_s);
      if (speed <= limit_m_s_) return value_;
      const long long key = std::llround(speed / kSpeedResolution_m_s);
      if (key != cached_speed_key_) {
        cached_speed_key_ = key;
        cached_value_ = bestGridCreep(normal_load_N_, key * kSpeedResolution_m_s, patch_, friction_,
                                      grid_step_, grid_max_);
      }
      return cached_value_;
    }
  }
  return value_;
}

}  // namespace locosim
