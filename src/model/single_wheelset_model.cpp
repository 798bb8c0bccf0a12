// locosim — single-wheelset reference model (see single_wheelset_model.h).
#include "model/single_wheelset_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "contact/adhesion_limit.h"
#include "control/slip_estimator.h"
#include "core/errors.h"
#include "core/creep_step_guard.h"
#include "core/heun.h"
#include "core/trapezoid_integral.h"
#include "model/traction_channels.h"
#include "powertrain/drive_table.h"

namespace locosim {
namespace {

enum StateIndex { kOmega = 0, kSpeed = 1, kPosition = 2 };
using State = std::array<double, 3>;


}  // namespace

RunStatistics SingleWheelsetModel::run(ResultSink& sink, const RunMonitor& monitor) {
  const Scenario& sc = scenario_;
  const SimulationSettings& sim = sc.simulation;
  const double h = sim.step_s;
  const long long steps = std::llround(sc.simulation.duration_s / h);
  const int axles = sc.train.locomotive_axles;
  const double r = sc.wheelset.wheel_radius_m;
  const double J = sc.wheelset.pitch_inertia_kg_m2;
  const double wheel_load = sc.staticWheelLoad_N();
  const double train_mass = sc.train.totalMass_kg();
  const bool constant_speed = sc.motion == MotionMode::ConstantSpeed;
  const TrainResistance resistance(sc.train, sc.resistance, sc.grade);

  std::vector<PolachFriction> friction(sc.friction.size());
  for (int i = 0; i < sc.friction.size(); ++i) friction[i] = sc.friction.get(i).parameters;

  ChannelLayout layout;
  const TractionChannels ch(layout, 1, sc.friction.names());
  const std::unique_ptr<TractionDrive> drive = makeTractionDrive(sc.drive, {{0}}, 1);
  drive->declareChannels(layout);
  sink.begin(layout);
  drive->writeAttributes(sink);
  sink.setAttribute("/friction", "condition_names", sc.friction.namesList(","));
  std::vector<double> row(layout.rowSize(), 0.0);

  PowerPlant plant(sc.power_plant, axles, r, h);
  PiSlipController controller(sc.control.gains, sim.controlPeriod_s());
  CreepTarget target = sc.control.creep_target;
  AdhesionOptimumCache optimum;

  State x{sc.initial_speed_m_s / r, sc.initial_speed_m_s, 0.0};  // pure rolling at start

  // Low-speed guard (core/creep_step_guard.h): λ = r²·k_axle/(J·max(|V|, floor)) with the
  // stiffest defined friction condition's Kalker slope.
  double stiffest_slope = 0.0;
  for (const PolachFriction& f : friction) stiffest_slope = std::max(stiffest_slope, 2.0 * polachSmallCreepSlope(sc.contact, f));
  const double contact_rate = r * r * stiffest_slope / J;  // λ·V [m/s²]
  // Above this speed h·λ is below kMaxStepTimesRate with a margin far beyond rounding: one
  // sub-step, without the divisions of the guard.
  const double one_substep_speed = contact_rate * h / kMaxStepTimesRate * (1.0 + 1e-9);
  auto substepsFor = [&](double t, double speed) {
    const double floor_speed = std::max(std::fabs(speed), sim.creep_speed_floor_m_s);
    if (floor_speed > one_substep_speed) return 1;
    return creepSubsteps(h, contact_rate / floor_speed, t,
                         [&] { return "axle 1 creep dynamics at " + messageNumber(speed) + " m/s"; });
  };

  // Signals sampled at the last control instant and held (zero-order hold).
  double notch = 0.0, effort_demand = 0.0, creep_target = 0.0, torque_command = 0.0, reduction = 0.0;
  bool power_limited = false;
  // Contact quantities of Heun's first stage, i.e. at the start of the step.
  struct ContactSample { double creep, slip_velocity, force, resistance, acceleration; int condition; } sample{};
  bool take_sample = true;  // the first stage of the first sub-step is the start of the row
  double torque_start = 0.0, torque_end = 0.0;   // over the output step
  double torque_a = 0.0, torque_b = 0.0;         // over the current sub-step
  double reference_start = 0.0;

  auto derivative = [&](int stage, double t, const State& s, State& dsdt) {
    const double V = constant_speed ? sc.initial_speed_m_s : s[kSpeed];
    const double wheel_speed = s[kOmega] * r;
    const double slip_velocity = wheel_speed - V;
    const double creep = estimateCreep(wheel_speed, V, sim.creep_speed_floor_m_s);
    const int condition = sc.friction_schedule.conditionAt(t, s[kPosition]);
    const double force = 2.0 * polachCreepForce(wheel_load, creep, slip_velocity, sc.contact, friction[condition]);
    const double opposing = resistance.total(V);
    dsdt[kOmega] = ((stage == 0 ? torque_a : torque_b) - force * r) / J;
    dsdt[kSpeed] = constant_speed ? 0.0 : (axles * force - opposing) / train_mass;
    dsdt[kPosition] = V;
    if (stage == 0 && take_sample) sample = ContactSample{creep, slip_velocity, force, opposing, dsdt[kSpeed], condition};
  };

  TrapezoidIntegral rail_energy;
  auto record = [&](double t, const State& s) {
    const double V = constant_speed ? sc.initial_speed_m_s : s[kSpeed];
    // Every wheel of the n_m axles rolls at the vehicle's ground speed V.
    const double rail_power = axles * sample.force * V;
    rail_energy.add(t, rail_power);
    row[ch.acceleration] = sample.acceleration;
    row[ch.rail_power] = rail_power;
    row[ch.rail_energy] = rail_energy.value();
    for (int w = 0; w < 2; ++w) {  // 1L, 1R: each carries half the axle's load and force
      row[ch.wheel_load + w] = wheel_load;
      row[ch.wheel_force + w] = 0.5 * sample.force;
      row[ch.wheel_creep + w] = sample.creep;
      row[ch.wheel_slip_velocity + w] = sample.slip_velocity;
    }
    row[ch.time] = t;
    row[ch.speed] = V;
    row[ch.position] = s[kPosition];
    row[ch.resistance] = sample.resistance;
    row[ch.tractive_effort] = axles * sample.force;
    row[ch.notch] = notch;
    row[ch.effort_demand] = effort_demand;
    row[ch.power_limited] = power_limited ? 1.0 : 0.0;
    row[ch.condition] = sample.condition;
    row[ch.omega] = s[kOmega];
    row[ch.wheel_speed] = s[kOmega] * r;
    row[ch.creep] = sample.creep;
    row[ch.slip_velocity] = sample.slip_velocity;
    row[ch.creep_target] = creep_target;
    row[ch.torque_ref] = reference_start;
    row[ch.torque_command] = torque_command;
    row[ch.torque] = torque_start;
    row[ch.creep_force] = sample.force;
    row[ch.normal_load] = 2.0 * wheel_load;
    row[ch.mu_est] = sample.force / (2.0 * wheel_load);
    row[ch.mu_max] = optimum.get(wheel_load, V, sample.condition, sc.contact, friction[sample.condition]).coefficient;
    row[ch.active] = controller.active() ? 1.0 : 0.0;
    row[ch.torque_reduction] = reduction;
    drive->writeChannels(row.data());
    sink.appendRow(row.data());
  };

  // A state that is no longer finite: reported at the start of the step that meets it.
  auto checkState = [&](double t, const State& s) {
    const char* bad = !std::isfinite(s[kOmega]) ? "axle 1 omega"
                      : !std::isfinite(s[kSpeed]) ? "vehicle speed"
                      : !std::isfinite(s[kPosition]) ? "vehicle position" : nullptr;
    if (bad) throw SimulationError("numerical blow-up at t = " + messageNumber(t) + " s: " + bad + " is not finite");
  };
  // The contact Heun's first stage found at the start of the row, at no extra evaluation.
  auto checkContact = [&](double t) {
    if (!std::isfinite(sample.force))
      throw SimulationError("numerical blow-up at t = " + messageNumber(t) + " s: axle 1 creep_force is not finite");
    if (std::fabs(sample.creep) > sim.max_creep)
      throw SimulationError("runaway wheel spin at t = " + messageNumber(t) + " s: axle 1 creep = " +
                            messageNumber(sample.creep) + " exceeds simulation.max_creep = " + messageNumber(sim.max_creep));
  };

  // Progress and the cancel flag every 0.5 % of the run, and at least every 1000 steps, so a
  // signal ends even a very long run promptly.
  const long long progress_every = std::clamp<long long>(steps / 200, 1, 1000);
  // Steps until the next control instant and the next progress report (n % period == 0).
  int until_control = 0;
  long long until_progress = 0;
  for (long long n = 0; n < steps; ++n) {
    const double t = n * h;
    const bool control_instant = until_control == 0;
    until_control = (control_instant ? sim.control_every_steps : until_control) - 1;
    if (control_instant) {
      const double V = constant_speed ? sc.initial_speed_m_s : x[kSpeed];
      const int condition = sc.friction_schedule.conditionAt(t, x[kPosition]);
      notch = sc.notch.notchAt(t);
      effort_demand = plant.demandedEffort(notch, V);
      power_limited = sc.power_plant.curve.powerLimited(notch, V);
      creep_target = target.at(V, condition);
      const double creep_estimate = estimateCreep(x[kOmega] * r, V, sim.creep_speed_floor_m_s);
      reduction = sc.control.enabled ? controller.update(creep_target, creep_estimate, plant.referenceTorque()) : 0.0;
      torque_command = plant.limitTorque(plant.referenceTorque() + reduction);
    }
    checkState(t, x);
    torque_start = drive->axleTorque_Nm(0);
    reference_start = plant.referenceTorque();
    const State x_start = x;
    plant.advance(effort_demand);
    drive->advance(&torque_command, &x[kOmega], h);
    torque_end = drive->axleTorque_Nm(0);
    const int substeps = substepsFor(t, constant_speed ? sc.initial_speed_m_s : x[kSpeed]);
    // The torque ramps linearly over the step; x / 1 is x, so one sub-step skips the divisions.
    const double hs = substeps == 1 ? h : h / substeps;
    const double torque_rise = torque_end - torque_start;
    for (int j = 0; j < substeps; ++j) {
      take_sample = j == 0;
      const double rise_a = torque_rise * j, rise_b = torque_rise * (j + 1);
      torque_a = torque_start + (substeps == 1 ? rise_a : rise_a / substeps);
      torque_b = torque_start + (substeps == 1 ? rise_b : rise_b / substeps);
      heunStep(x, t + j * hs, hs, derivative);
    }
    checkContact(t);
    record(t, x_start);
    const bool progress_instant = until_progress == 0;
    until_progress = (progress_instant ? progress_every : until_progress) - 1;
    if (progress_instant) {
      if (monitor.cancel && monitor.cancel->load(std::memory_order_relaxed))
        throw RunCancelled("run cancelled at t = " + messageNumber(t) + " s");
      if (monitor.progress) monitor.progress(static_cast<double>(n) / steps);
    }
  }
  // Final row: the contact at the end state.
  const double t_end = steps * h;
  torque_start = torque_a = drive->axleTorque_Nm(0);
  reference_start = plant.referenceTorque();
  take_sample = true;
  State unused{};
  checkState(t_end, x);
  derivative(0, t_end, x, unused);
  checkContact(t_end);
  record(t_end, x);
  if (monitor.progress) monitor.progress(1.0);
  return RunStatistics{t_end, steps, {}};
}

}  // namespace locosim
