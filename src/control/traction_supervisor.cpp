// locosim — the strategy supervisor (see traction_supervisor.h).
#include "control/traction_supervisor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace locosim {
namespace {

constexpr double kNotHolding = std::numeric_limits<double>::quiet_NaN();

std::string kmh(double speed_m_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f km/h", speed_m_s * 3.6);
  return text;
}

}  // namespace

TractionSupervisor::TractionSupervisor(const SupervisorSettings& settings, double sample_period_s)
    : settings_(settings),
      estimator_(sample_period_s, settings.acceleration_window_s),
      detector_(sample_period_s, settings.acceleration_window_s, settings.acceleration_threshold_m_s2),
      invalid_since_(kNotHolding),
      disagree_since_(kNotHolding),
      ok_since_(kNotHolding) {}

double TractionSupervisor::holding(bool condition, double time_s, double& since) {
  if (!condition) {
    since = kNotHolding;
    return -1.0;
  }
  if (std::isnan(since)) since = time_s;
  return time_s - since;
}

void TractionSupervisor::switchTo(ControlStrategy to, double time_s, std::string reason) {
  if (to == decision_.strategy) return;
  switches_.push_back({time_s, decision_.strategy, to, std::move(reason)});
  decision_.strategy = to;
}

const SupervisorDecision& TractionSupervisor::update(const SupervisorInputs& in) {
  const SupervisorSettings& s = settings_;
  acceleration_limit_m_s2_ =
      std::max((1.0 + s.acceleration_margin) * in.achievable_acceleration_m_s2, kMinimumAccelerationLimit_m_s2);
  const double wheel_speed = estimator_.update(in.axle_speed_m_s, acceleration_limit_m_s2_);
  const std::array<double, AxleSlipDetector::kAxles>& signal =
      detector_.update(in.axle_speed_m_s, wheel_speed, std::max(in.speed_floor_m_s, s.slip_speed_floor_m_s));

  // The radar against the wheel-based estimate.
  const double radar = in.radar_speed_m_s;
  const double lowest = wheel_speed / (1.0 + 2.0 * std::max(in.creep_target_max, 0.0)) - s.radar_disagreement_m_s;
  const double highest = wheel_speed + s.radar_disagreement_m_s;
  const bool disagreeing = in.radar_valid && (radar < lowest || radar > highest);
  const bool radar_ok = in.radar_valid && !disagreeing;
  const double invalid_for = holding(!in.radar_valid, in.time_s, invalid_since_);
  const double disagree_for = holding(disagreeing, in.time_s, disagree_since_);
  const double ok_for = holding(radar_ok, in.time_s, ok_since_);

  const double v_up = s.starting_speed_m_s;
  const double v_down = s.starting_speed_m_s - s.hysteresis_m_s;
  const double v_should_be_valid = v_up + s.hysteresis_m_s;
  const bool dropped_out = invalid_for >= s.dropout_time_s;
  const bool disagreed = disagree_for >= s.disagreement_time_s;
  auto disagreement = [&] {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f s", disagree_for);
    return "radar " + kmh(radar) + " disagrees with the wheel-based " + kmh(wheel_speed) + " for " + text;
  };

  if (!started_) {
    started_ = true;
    decision_.strategy = wheel_speed >= v_up && radar_ok ? ControlStrategy::Creep : ControlStrategy::Starting;
  } else {
    switch (decision_.strategy) {
      case ControlStrategy::Starting:
        if (wheel_speed >= v_up && radar_ok)
          switchTo(ControlStrategy::Creep, in.time_s,
                   "wheel-based speed " + kmh(wheel_speed) + " reached the starting speed, radar valid at " + kmh(radar));
        else if (wheel_speed >= v_should_be_valid && dropped_out)
          switchTo(ControlStrategy::Safety, in.time_s, "radar invalid above " + kmh(v_should_be_valid));
        else if (wheel_speed >= v_should_be_valid && disagreed)
          switchTo(ControlStrategy::Safety, in.time_s, disagreement());
        break;
      case ControlStrategy::Creep: {
        const double ground = in.radar_valid ? radar : wheel_speed;
        if (ground < v_down)
          switchTo(ControlStrategy::Starting, in.time_s, "ground speed " + kmh(ground) + " below " + kmh(v_down));
        else if (dropped_out && wheel_speed < v_should_be_valid)
          switchTo(ControlStrategy::Starting, in.time_s, "radar invalid at a wheel-based " + kmh(wheel_speed));
        else if (dropped_out)
          switchTo(ControlStrategy::Safety, in.time_s, "radar drop-out (invalid at a wheel-based " + kmh(wheel_speed) + ")");
        else if (disagreed)
          switchTo(ControlStrategy::Safety, in.time_s, disagreement());
        break;
      }
      case ControlStrategy::Safety:
        if (wheel_speed < v_down)
          switchTo(ControlStrategy::Starting, in.time_s, "wheel-based speed " + kmh(wheel_speed) + " below " + kmh(v_down));
        else if (ok_for >= s.hold_s)
          switchTo(ControlStrategy::Creep, in.time_s, "radar valid and agreeing again (" + kmh(radar) + ")");
        break;
    }
  }

  if (decision_.strategy == ControlStrategy::Creep) {
    decision_.ground_speed_m_s = radar;
    decision_.use_slip_signal = false;
  } else {
    decision_.ground_speed_m_s = wheel_speed;
    decision_.use_slip_signal = true;
    decision_.slip_signal = signal;
  }
  return decision_;
}

}  // namespace locosim
