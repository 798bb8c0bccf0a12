// locosim — rail cleaning and sanding (see rail_cleaning.h).
#include "contact/rail_cleaning.h"

#include <algorithm>
#include <cmath>

namespace locosim {

std::vector<double> railCleaningLevels(const std::vector<double>& positions, double direction, double efficiency,
                                       double recovery_length_m) {
  std::vector<double> levels(positions.size(), 0.0);
  for (std::size_t k = 0; k < positions.size(); ++k) {
    double remaining = 1.0;  // fraction of the contamination left where wheel k runs
    for (std::size_t j = 0; j < positions.size(); ++j) {
      const double d = (positions[j] - positions[k]) * direction;
      if (j != k && d > 0.0) remaining *= 1.0 - efficiency * std::exp(-d / recovery_length_m);
    }
    levels[k] = 1.0 - remaining;
  }
  return levels;
}

std::vector<double> sandLevels(const std::vector<double>& positions, double direction, double level_at_leading,
                               double recovery_length_m) {
  std::vector<double> levels(positions.size(), 0.0);
  if (positions.empty()) return levels;
  double front = positions.front() * direction;
  for (double x : positions) front = std::max(front, x * direction);
  for (std::size_t k = 0; k < positions.size(); ++k)
    levels[k] = level_at_leading * std::exp(-(front - positions[k] * direction) / recovery_length_m);
  return levels;
}

PolachFriction blendFriction(const PolachFriction& a, const PolachFriction& b, double weight) {
  const double u = 1.0 - weight;
  return PolachFriction{u * a.mu_static + weight * b.mu_static, u * a.ratio_A + weight * b.ratio_A,
                        u * a.decay_B_s_per_m + weight * b.decay_B_s_per_m, u * a.reduction_kA + weight * b.reduction_kA,
                        u * a.reduction_kS + weight * b.reduction_kS};
}

PolachFriction raiseFriction(const PolachFriction& a, const PolachFriction& b, double weight) {
  auto up = [weight](double from, double to) { return from + weight * std::max(0.0, to - from); };
  auto down = [weight](double from, double to) { return from + weight * std::min(0.0, to - from); };
  return PolachFriction{up(a.mu_static, b.mu_static), up(a.ratio_A, b.ratio_A), down(a.decay_B_s_per_m, b.decay_B_s_per_m),
                        up(a.reduction_kA, b.reduction_kA), up(a.reduction_kS, b.reduction_kS)};
}

RailSurfaceConditions::RailSurfaceConditions(const RailCleaningSettings& settings, std::vector<PolachFriction> friction,
                                             int wheels_per_rail)
    : settings_(settings), friction_(std::move(friction)), cleaning_(wheels_per_rail, 0.0), sand_(wheels_per_rail, 0.0) {}

void RailSurfaceConditions::update(double time_s, const std::vector<double>& positions, double velocity_m_s) {
  if (velocity_m_s > 0.0) direction_ = 1.0;
  if (velocity_m_s < 0.0) direction_ = -1.0;
  if (settings_.enabled)
    cleaning_ = railCleaningLevels(positions, direction_, settings_.efficiency, settings_.recovery_length_m);
  const SandingSettings& s = settings_.sanding;
  if (s.enabled && time_s >= s.from_s && time_s < s.until_s)
    sand_ = sandLevels(positions, direction_, s.level_at_leading_axle, s.recovery_length_m);
  else
    std::fill(sand_.begin(), sand_.end(), 0.0);
}

PolachFriction RailSurfaceConditions::friction(int index, int condition) const {
  PolachFriction f = friction_[condition];
  if (settings_.enabled) f = blendFriction(f, friction_[settings_.limit_condition], cleaning_[index]);
  if (settings_.sanding.enabled && sand_[index] > 0.0) f = raiseFriction(f, friction_[settings_.sanding.condition], sand_[index]);
  return f;
}

}  // namespace locosim
