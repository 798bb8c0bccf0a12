// locosim — comparison figures (see comparison_metrics.h).
#include "io/comparison_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace locosim {

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}

const std::vector<FigureSpec>& figureSpecs() {
  static const std::vector<FigureSpec> specs = {
      {"mean_tractive_effort_N", "N", false,
       "mean total tractive effort over the traction phase (first row with notch > 0 until the target speed, or the end)"},
      {"traction_phase_s", "s", false, "duration of the traction phase"},
      {"time_to_target_s", "s", false, "time at which the target speed is reached (NaN: no target or not reached)"},
      {"distance_to_target_m", "m", false, "distance travelled when the target speed is reached (NaN: as time_to_target_s)"},
      {"rail_energy_J", "J", false, "energy delivered at the rail, integral of F_total*V dt over the run"},
      {"utilisation", "1", true, "mean adhesion utilisation mu/mu_max per axle over the traction phase, mu_max at the live load"},
      {"max_creep", "1", true, "maximum creep per axle over the run"},
      {"slip_energy_J", "J", true, "slip energy integral of F*w dt per axle over the run (a wear indicator)"},
      {"bogie_torque_share", "1", true,
       "the axle's mean torque over the traction phase / its bogie's (1/3 = equal sharing; NaN for a single wheelset)"},
  };
  return specs;
}

std::vector<double> figureValues(const ComparisonFigures& f, const std::string& name) {
  if (name == "mean_tractive_effort_N") return {f.mean_tractive_effort_N};
  if (name == "traction_phase_s") return {f.traction_phase_s};
  if (name == "time_to_target_s") return {f.time_to_target_s};
  if (name == "distance_to_target_m") return {f.distance_to_target_m};
  if (name == "rail_energy_J") return {f.rail_energy_J};
  if (name == "utilisation") return f.utilisation;
  if (name == "max_creep") return f.max_creep;
  if (name == "slip_energy_J") return f.slip_energy_J;
  if (name == "bogie_torque_share") return f.bogie_torque_share;
  throw std::invalid_argument("no comparison figure '" + name + "'");
}

void writeFigures(ResultSink& sink, const ComparisonFigures& figures) {
  sink.setAttribute("/summary", "description",
                    "figures of the run computed from every integration step (before output decimation); "
                    "per-axle figures are vectors over the axles 1..n; NaN where a figure does not apply");
  for (const FigureSpec& spec : figureSpecs()) sink.setAttribute("/summary", spec.name, figureValues(figures, spec.name), spec.unit);
}

void ComparisonMetrics::begin(const ChannelLayout& layout) {
  auto at = [&](const char* path) {
    const int channel = layout.find(path);
    if (channel < 0) throw std::invalid_argument(std::string("a comparison needs the channel ") + path);
    return layout.offset(channel);
  };
  time_ = at("/time");
  speed_ = at("/vehicle/speed");
  position_ = at("/vehicle/position");
  effort_ = at("/vehicle/tractive_effort");
  notch_ = at("/power_plant/notch");
  creep_ = at("/axles/creep");
  mu_ = at("/axles/mu_est");
  mu_max_ = at("/axles/mu_max");
  force_ = at("/axles/creep_force");
  slip_ = at("/axles/slip_velocity");
  torque_ = at("/axles/torque");
  axles_ = layout.channels()[layout.find("/axles/creep")].columns;
  figures_.utilisation.assign(axles_, 0.0);
  figures_.max_creep.assign(axles_, 0.0);
  figures_.slip_energy_J.assign(axles_, 0.0);
  utilisation_sum_.assign(axles_, 0.0);
  torque_sum_.assign(axles_, 0.0);
  previous_force_.assign(axles_, 0.0);
  previous_slip_.assign(axles_, 0.0);
  next_.begin(layout);
}

void ComparisonMetrics::appendRow(const double* row) {
  next_.appendRow(row);
  const double t = row[time_];
  for (int a = 0; a < axles_; ++a) figures_.max_creep[a] = std::max(figures_.max_creep[a], row[creep_ + a]);
  if (have_previous_) {
    const double dt = t - previous_time_;
    // Trapezoidal integrals over the step.
    figures_.rail_energy_J += 0.5 * dt * (row[effort_] * row[speed_] + previous_effort_ * previous_speed_);
    for (int a = 0; a < axles_; ++a)
      figures_.slip_energy_J[a] += 0.5 * dt * (row[force_ + a] * row[slip_ + a] + previous_force_[a] * previous_slip_[a]);
    if (traction_ && !reached_) {
      effort_integral_ += 0.5 * dt * (row[effort_] + previous_effort_);
      phase_time_ += dt;
    }
  }
  if (!traction_ && row[notch_] > 0.0) {
    traction_ = true;
    phase_start_ = t;
  }
  if (traction_ && !reached_) {
    for (int a = 0; a < axles_; ++a)
      if (row[mu_max_ + a] > 0.0) utilisation_sum_[a] += row[mu_ + a] / row[mu_max_ + a];
    for (int a = 0; a < axles_; ++a) torque_sum_[a] += row[torque_ + a];
    ++utilisation_rows_;
    if (std::isfinite(target_) && row[speed_] >= target_) {
      reached_ = true;
      figures_.time_to_target_s = t;
      figures_.distance_to_target_m = row[position_];
    }
  }
  previous_time_ = t;
  previous_effort_ = row[effort_];
  previous_speed_ = row[speed_];
  std::copy(row + force_, row + force_ + axles_, previous_force_.begin());
  std::copy(row + slip_, row + slip_ + axles_, previous_slip_.begin());
  have_previous_ = true;
}

ComparisonFigures ComparisonMetrics::figures() const {
  ComparisonFigures out = figures_;
  out.traction_phase_s = phase_time_;
  out.mean_tractive_effort_N = phase_time_ > 0.0 ? effort_integral_ / phase_time_ : kNaN;
  for (int a = 0; a < axles_; ++a) out.utilisation[a] = utilisation_rows_ ? utilisation_sum_[a] / utilisation_rows_ : kNaN;
  const int per_bogie = axles_ == 6 ? 3 : axles_;
  out.bogie_torque_share.assign(axles_, kNaN);
  for (int a = 0; axles_ > 1 && a < axles_; ++a) {
    double bogie = 0.0;
    for (int b = a - a % per_bogie; b < a - a % per_bogie + per_bogie; ++b) bogie += torque_sum_[b];
    if (bogie > 0.0) out.bogie_torque_share[a] = torque_sum_[a] / bogie;
  }
  return out;
}

}  // namespace locosim
