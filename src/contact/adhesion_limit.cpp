// locosim — adhesion optimum search (see adhesion_limit.h).
#include "contact/adhesion_limit.h"

#include <cmath>

namespace locosim {
namespace {

double forceAt(double creep, double normal_load_N, double speed_m_s, const ContactPatch& patch,
               const PolachFriction& friction) {
  return polachCreepForce(normal_load_N, creep, creep * speed_m_s, patch, friction);
}

}  // namespace

AdhesionOptimum findAdhesionOptimum(double normal_load_N, double speed_m_s, const ContactPatch& patch,
                                    const PolachFriction& friction, double max_creep) {
  AdhesionOptimum best;
  if (!(normal_load_N > 0.0) || !(max_creep > 0.0)) return best;
  // Coarse scan on a logarithmic grid from 1e-5·max to max (the curve is unimodal or
  // monotonic, but its peak can sit anywhere from 1e-3 to 1).
  constexpr int kScanPoints = 48;
  const double lowest = max_creep * 1e-5;
  const double ratio = std::pow(max_creep / lowest, 1.0 / (kScanPoints - 1));
  int best_index = 0;
  double best_force = -1.0;
  for (int i = 0; i < kScanPoints; ++i) {
    const double creep = lowest * std::pow(ratio, i);
    const double force = forceAt(creep, normal_load_N, speed_m_s, patch, friction);
    if (force > best_force) {
      best_force = force;
      best_index = i;
    }
  }
  // Golden-section refinement between the scan neighbours of the best point.
  double lo = best_index > 0 ? lowest * std::pow(ratio, best_index - 1) : 0.0;
  double hi = best_index < kScanPoints - 1 ? lowest * std::pow(ratio, best_index + 1) : max_creep;
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = forceAt(x1, normal_load_N, speed_m_s, patch, friction);
  double f2 = forceAt(x2, normal_load_N, speed_m_s, patch, friction);
  while (hi - lo > 1e-7 * max_creep) {
    if (f1 < f2) {
      lo = x1; x1 = x2; f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = forceAt(x2, normal_load_N, speed_m_s, patch, friction);
    } else {
      hi = x2; x2 = x1; f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = forceAt(x1, normal_load_N, speed_m_s, patch, friction);
    }
  }
  const double creep = 0.5 * (lo + hi);
  const double force = forceAt(creep, normal_load_N, speed_m_s, patch, friction);
  if (force >= best_force) {
    best.creep = creep;
    best.force_N = force;
  } else {
    best.creep = lowest * std::pow(ratio, best_index);
    best.force_N = best_force;
  }
  best.coefficient = best.force_N / normal_load_N;
  return best;
}

double bestGridCreep(double normal_load_N, double speed_m_s, const ContactPatch& patch,
                     const PolachFriction& friction, double grid_step, double grid_max) {
  const int points = static_cast<int>(std::floor(grid_max / grid_step + 1e-9));
  double best_creep = 0.0, best_force = 0.0;
  for (int i = 1; i <= points; ++i) {
    const double creep = i * grid_step;
    const double force = forceAt(creep, normal_load_N, speed_m_s, patch, friction);
    if (force > best_force) {
      best_force = force;
      best_creep = creep;
    }
  }
  return best_creep;
}

const AdhesionOptimum& AdhesionOptimumCache::get(double normal_load_N, double speed_m_s, int condition,
                                                 const ContactPatch& patch, const PolachFriction& friction) {
  // The same inputs as the last call give the same keys (a held speed, a constant load).
  if (speed_m_s == last_speed_ && normal_load_N == last_load_ && condition == entries_[last_].condition)
    return entries_[last_].value;
  last_speed_ = speed_m_s;
  last_load_ = normal_load_N;
  // For q ≥ 0, llround(q) is k exactly when k − 0.5 ≤ q < k + 0.5 (ties away from zero): a quotient in
  // the last key's interval keeps it without the library call (k ± 0.5 are exact doubles).
  auto keyOf = [](double q, long long last) {
    const double k = static_cast<double>(last);
    return last >= 0 && q >= 0.0 && q >= k - 0.5 && q < k + 0.5 ? last : std::llround(q);
  };
  const Entry& previous = entries_[last_];
  const long long speed_key = keyOf(std::fabs(speed_m_s) / speed_resolution_, previous.speed_key);
  const long long load_key = keyOf(normal_load_N / load_resolution_, previous.load_key);
  for (int i = 0; i < kEntries; ++i) {
    const Entry& e = entries_[i];
    if (e.speed_key == speed_key && e.load_key == load_key && e.condition == condition) {
      last_ = i;
      return e.value;
    }
  }
  Entry& e = entries_[next_];
  e.speed_key = speed_key;
  e.load_key = load_key;
  e.condition = condition;
  e.value = findAdhesionOptimum(load_key * load_resolution_, speed_key * speed_resolution_, patch, friction);
  last_ = next_;
  next_ = (next_ + 1) % kEntries;
  return e.value;
}

}  // namespace locosim
