// locosim — the full Co-Co locomotive model (see locomotive_model.h).
#include "model/locomotive_model.h"

#include <Simbody.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "contact/adhesion_limit.h"
#include "control/slip_estimator.h"
#include "control/traction_controller.h"
#include "control/traction_supervisor.h"
#include "core/creep_step_guard.h"
#include "core/errors.h"
#include "core/trapezoid_integral.h"
#include "core/units.h"
#include "model/locomotive_mechanics.h"
#include "model/multirate_wheelsets.h"
#include "model/traction_channels.h"
#include "powertrain/drive_table.h"
#include "sensors/sensor_suite.h"

namespace locosim {
namespace {

using SimTK::Vec3;

bool allFinite(const SimTK::Vector& v) {
  return std::isfinite(v.normSqr());  // NaN or ±∞ in any entry (or an overflowing one) makes it not finite
}

constexpr int kAxles = LocomotiveDescription::kAxles;
constexpr int kWheels = LocomotiveMechanics::kWheels;

/// The channels every full-model variant has beyond the common ones.
struct LocomotiveChannels {
  int coupler, substeps, reference_axle, redistribution;
  int radar_speed, radar_valid, axle_speed, strategy, control_ground_speed;

  LocomotiveChannels(ChannelLayout& l, const std::vector<std::vector<int>>& groups) {
    const int controllers = static_cast<int>(groups.size());
    l.addCoordinate(groupCoordinate("controller", "slip controller number", groups));
    redistribution = l.add({"/control/torque_redistribution", "axle", kAxles, "N*m",
                            "torque handed to an axle below its target from the slipping groups' reductions (redistribute_torque)"});
    reference_axle = l.add({"/control/reference_axle", "controller", controllers, "1",
                            "axle (1…6) each controller regulates, chosen by the detection block; 0 = group mean",
                            ChannelType::Int32});
    strategy = l.add(ChannelSpec("/control/strategy", "1",
                                 "strategy of the supervisor: 0 starting, 1 creep (radar), 2 safety (wheel-based); "
                                 "1 throughout without control.supervisor",
                                 ChannelType::Int32)
                         .flags({"starting", "creep", "safety"}));
    control_ground_speed = l.add({"/control/ground_speed", "m/s",
                                  "ground speed the slip controllers use: the radar's in creep mode, the wheel-based "
                                  "estimate in starting and safety mode"});
    radar_speed = l.add({"/sensors/radar_speed", "m/s", "ground speed measured by the radar (its last valid one while invalid)"});
    radar_valid = l.add(ChannelSpec("/sensors/radar_valid", "1", "1 while the radar reports a valid speed", ChannelType::UInt8)
                            .flags({"invalid", "valid"}));
    axle_speed = l.add({"/sensors/axle_speed", "axle", kAxles, "rad/s", "angular speed of each axle measured by its wheel-speed sensor"});
    coupler = l.add({"/coupler/force", "N", "coupler force to the trailing train, tension positive"});
    substeps = l.add({"/numerics/substeps", "1", "integration sub-steps of the step starting at this row (low-speed guard)",
                      ChannelType::Int32});
  }
};

/// The rail-cleaning and sanding channels (contact/rail_cleaning.h), there only when either is on.
struct RailSurfaceChannels {
  int cleaning = -1, sand = -1, mu_static = -1;

  RailSurfaceChannels(ChannelLayout& l, bool active) {
    if (!active) return;
    cleaning = l.add({"/wheels/cleaning_level", "wheel", kWheels, "1",
                      "rail cleaning level c the wheel sees from the wheels ahead of it: 0 the scheduled condition, "
                      "1 the cleaning limit condition"});
    sand = l.add({"/wheels/sand_level", "wheel", kWheels, "1",
                  "sand level sigma the wheel sees: 0 none, 1 the sanded condition"});
    mu_static = l.add({"/wheels/friction_coefficient_static", "wheel", kWheels, "1",
                       "Polach mu_s the wheel sees after rail cleaning and sanding"});
  }
  void write(double* row, const std::array<WheelContact, kWheels>& wheels) const {
    if (cleaning < 0) return;
    for (int w = 0; w < kWheels; ++w) {
      row[cleaning + w] = wheels[w].cleaning_level;
      row[sand + w] = wheels[w].sand_level;
      row[mu_static + w] = wheels[w].mu_static;
    }
  }
};

}  // namespace

RunStatistics LocomotiveModel::run(ResultSink& sink, const RunMonitor& monitor) {
  const Scenario& sc = scenario_;
  const LocomotiveDescription& d = *sc.locomotive;
  const SimulationSettings& sim = sc.simulation;
  const double h = sim.step_s;
  const long long steps = std::llround(sim.duration_s / h);
  const double r = d.wheelRadius_m();
  const bool constant_speed = sc.motion == MotionMode::ConstantSpeed;
  const double V0 = sc.initial_speed_m_s;

  // ---- the multibody system: planar or spatial (model/locomotive_mechanics.h) -------------
  const std::unique_ptr<LocomotiveMechanics> mechanics = makeLocomotiveMechanics(sc);
  SimTK::MultibodySystem& system = mechanics->system();
  SimTK::State& state = mechanics->state();
  const double train_x0 = mechanics->trainStartCoordinate();

  // ---- traction control: locomotive, bogie or axle configuration -------------------------
  const std::unique_ptr<TractionController> control = makeTractionController(
      sc.control.configuration, sc.control.gains, sim.controlPeriod_s(), sc.control.reference_axle,
      sc.control.redistribute_torque);
  ControlOutputs control_out;
  control_out.reference_axle.assign(control->controllers(), 0);
  // ---- sensors between the plant and the controllers, and the strategy supervisor ------------
  std::optional<SensorSuite> sensors;
  try {
    sensors.emplace(sc.sensors, sim.controlPeriod_s(), kAxles);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(sc.source_file + ": sensors: " + e.what());
  }
  std::optional<TractionSupervisor> supervisor;
  if (sc.control.supervisor.enabled) supervisor.emplace(sc.control.supervisor, sim.controlPeriod_s());
  const double train_mass_kg = sc.train.totalMass_kg();  // the loader sets the locomotive's from its model file
  std::vector<double> true_omega(kAxles, 0.0);
  const SensedSpeeds* sensed = nullptr;
  double control_ground_speed = 0.0;

  // ---- output channels ------------------------------------------------------------------
  ChannelLayout layout;
  const TractionChannels ch(layout, kAxles, sc.friction.names());
  const LocomotiveChannels lc(layout, control->groups());
  const RailSurfaceChannels surface_channels(layout, sc.rail_cleaning.active());
  mechanics->declareChannels(layout);
  // ---- the drive: its inverters or generator follow the controller's groups ------------------
  const std::unique_ptr<TractionDrive> drive = makeTractionDrive(sc.drive, control->groups(), kAxles);
  drive->declareChannels(layout);
  sink.begin(layout);
  drive->writeAttributes(sink);
  sink.setAttribute("/friction", "condition_names", sc.friction.namesList(","));
  sink.setAttribute("/model", "axle_x", d.axleX_m(), "m");
  sink.setAttribute("/model", "coupler_height", {d.coupler().point.z}, "m");
  sink.setAttribute("/model", "mass", {d.totalMass_kg()}, "kg");
  sink.setAttribute("/model", "file", std::filesystem::absolute(d.path()).lexically_normal().string());
  sink.setAttribute("/model", "text", d.text());
  sink.setAttribute("/model", "urdf", d.urdfText());
  mechanics->writeAttributes(sink);
  std::vector<double> row(layout.rowSize(), 0.0);

  // ---- power plant, creep targets, adhesion optimum per axle -----------------------------
  PowerPlant plant(sc.power_plant, kAxles, r, h);
  std::vector<double> group_command(control->controllers(), 0.0);
  std::array<CreepTarget, kAxles> targets;
  std::array<AdhesionOptimumCache, kAxles> optimum;
  for (int i = 0; i < kAxles; ++i) {
    targets[i] = sc.control.creep_target;
    optimum[i] = AdhesionOptimumCache(0.05, 500.0);
  }
  const RigidBodyData& wheelset = d.bodies()[LocomotiveDescription::wheelsetBody(0)];
  const double mobility = r * r / wheelset.inertia[1] + 1.0 / wheelset.mass_kg;  // creep-mode inverse mass

  double notch = 0.0, effort_demand = 0.0;
  bool power_limited = false;
  std::array<double, kAxles> creep_target{}, command{}, reduction{}, redistribution{}, torque_start{}, torque_end{}, applied{};
  std::array<double, kAxles> reference_start{};
  LocomotiveMechanics::ControllerState controller_state{};  // mirrored into the State

  const int n_q = state.getNQ(), n_u = state.getNU();
  SimTK::Vector q0(n_q), u0(n_u), qdot0(n_q), udot0(n_u);
  const int train_q = mechanics->trainQIndex(), train_u = mechanics->trainUIndex();

  // One evaluation of the equations of motion at (t, q, u) with the given motor torques.
  auto evaluate = [&](double t, const SimTK::Vector& q, const SimTK::Vector& u, SimTK::Vector& qdot, SimTK::Vector& udot) {
    state.setTime(t);
    state.updQ() = q;
    state.updU() = u;
    if (constant_speed) {  // the trailing train is held at the scenario speed
      state.updQ()[train_q] = train_x0 + V0 * t;
      state.updU()[train_u] = V0;
    }
    mechanics->storeDriveState(state, applied, controller_state);
    system.realize(state, SimTK::Stage::Acceleration);
    qdot = state.getQDot();
    udot = state.getUDot();
    if (constant_speed) { qdot[train_q] = V0; udot[train_u] = 0.0; }
  };

  auto carbodySpeed = [&]() { return mechanics->carbodySpeed_m_s(); };
  auto axleSpin = [&](int axle) { return mechanics->axleSpin_rad_s(axle); };

  auto checkContact = [&](double t) {
    const auto& wheels = mechanics->wheels();
    // Messages are built only on the error path: this runs every step.
    auto name = [](int w) { return "axle " + std::to_string(w / 2 + 1) + (w % 2 ? " right" : " left") + " wheel"; };
    for (int w = 0; w < kWheels; ++w) {
      if (!std::isfinite(wheels[w].creep_force_N) || !std::isfinite(wheels[w].normal_load_N))
        throw SimulationError("numerical blow-up at t = " + messageNumber(t) + " s: " + name(w) +
                              " creep force or load is not finite");
      if (std::fabs(wheels[w].creep) > sim.max_creep)
        throw SimulationError("runaway wheel spin at t = " + messageNumber(t) + " s: " + name(w) + " creep = " +
                              messageNumber(wheels[w].creep) + " exceeds simulation.max_creep = " + messageNumber(sim.max_creep));
    }
  };

  TrapezoidIntegral rail_energy;

  int substeps = 1;
  auto captureControllerState = [&]() {
    controller_state[0] = plant.referenceTorque();
    for (int a = 0; a < kAxles; ++a) {
      controller_state[1 + a] = drive->axleTorque_Nm(a);
      controller_state[1 + kAxles + a] = a < control->controllers() ? control->integral(a) : 0.0;
    }
  };
  // The row of step t. A row the sink drops (rowsKeptEvery) gets the common channels alone:
  // the comparison figures read them from every step.
  auto record = [&](double t, bool whole) {
    const auto& wheels = mechanics->wheels();
    const double V = carbodySpeed();
    row[ch.time] = t;
    row[ch.speed] = V;
    row[ch.position] = mechanics->distance_m();
    row[ch.resistance] = mechanics->resistance_N();
    double total = 0.0;
    for (int a = 0; a < kAxles; ++a) {
      const WheelContact& left = wheels[2 * a];
      const WheelContact& right = wheels[2 * a + 1];
      const double load = left.normal_load_N + right.normal_load_N;
      const double force = left.creep_force_N + right.creep_force_N;
      total += force;
      const double omega = axleSpin(a);
      row[ch.omega + a] = omega;
      row[ch.wheel_speed + a] = omega * r;
      row[ch.creep + a] = 0.5 * (left.creep + right.creep);
      row[ch.slip_velocity + a] = 0.5 * (left.slip_velocity_m_s + right.slip_velocity_m_s);
      row[ch.creep_target + a] = creep_target[a];
      row[ch.torque_ref + a] = reference_start[a];
      row[ch.torque_command + a] = command[a];
      row[ch.torque + a] = torque_start[a];
      row[ch.creep_force + a] = force;
      row[ch.normal_load + a] = load;
      row[ch.mu_est + a] = load > 0.0 ? force / load : 0.0;
      row[ch.mu_max + a] = optimum[a].get(0.5 * load, left.ground_speed_m_s, left.condition, sc.contact,
                                          sc.friction.get(left.condition).parameters).coefficient;
      row[ch.active + a] = control_out.active[a] ? 1.0 : 0.0;
      row[ch.torque_reduction + a] = reduction[a];
    }
    row[ch.tractive_effort] = total;
    row[ch.notch] = notch;
    row[ch.effort_demand] = effort_demand;
    row[ch.power_limited] = power_limited ? 1.0 : 0.0;
    row[ch.condition] = wheels[0].condition;
    double rail_power = 0.0;
    for (int w = 0; w < kWheels; ++w) {
      row[ch.wheel_load + w] = wheels[w].normal_load_N;
      row[ch.wheel_force + w] = wheels[w].creep_force_N;
      row[ch.wheel_creep + w] = wheels[w].creep;
      row[ch.wheel_slip_velocity + w] = wheels[w].slip_velocity_m_s;
      rail_power += wheels[w].creep_force_N * wheels[w].ground_speed_m_s;
    }
    rail_energy.add(t, rail_power);
    row[ch.rail_power] = rail_power;
    row[ch.rail_energy] = rail_energy.value();
    if (!whole) {
      sink.appendRow(row.data());
      return;
    }
    surface_channels.write(row.data(), wheels);
    row[ch.acceleration] = mechanics->carbodyAcceleration_m_s2(udot0);
    row[lc.coupler] = mechanics->couplerForce_N();
    row[lc.strategy] = static_cast<double>(supervisor ? static_cast<int>(supervisor->strategy()) : 1);
    row[lc.control_ground_speed] = control_ground_speed;
    row[lc.radar_speed] = sensed->ground_speed_m_s;
    row[lc.radar_valid] = sensed->ground_speed_valid ? 1.0 : 0.0;
    for (int a = 0; a < kAxles; ++a) row[lc.axle_speed + a] = sensed->wheel_speed_rad_s[a];
    for (int c = 0; c < control->controllers(); ++c) row[lc.reference_axle + c] = control_out.reference_axle[c];
    for (int a = 0; a < kAxles; ++a) row[lc.redistribution + a] = redistribution[a];
    drive->writeChannels(row.data());
    row[lc.substeps] = substeps;
    mechanics->writeChannels(row.data(), udot0);
    sink.appendRow(row.data());
  };

  // Steps whose creep dynamics are too stiff for one explicit step are split (cf. the
  // single-wheelset model): λ = Σ_wheels |dF/ds|·(r²/J + 1/m)/max(|V|, floor) per axle.
  auto substepsNeeded = [&](double t) {
    const auto& wheels = mechanics->wheels();
    double worst = 0.0;
    for (int a = 0; a < kAxles; ++a) {
      const double V = std::max(std::fabs(wheels[2 * a].ground_speed_m_s), sim.creep_speed_floor_m_s);
      worst = std::max(worst, (wheels[2 * a].creep_slope_N + wheels[2 * a + 1].creep_slope_N) * mobility / V);
    }
    return creepSubsteps(h, worst, t, [] { return std::string("creep dynamics of the stiffest wheelset"); });
  };

  // Progress and the cancel flag every 0.5 % of the run, and at least every 1000 steps, so a
  // signal ends even a very long run promptly.
  const long long progress_every = std::clamp<long long>(steps / 200, 1, 1000);
  SimTK::Vector q_pred(n_q), u_pred(n_u), qdot1(n_q), udot1(n_u);
  // A sub-step's start: q0, u0 and their rates (evaluated here unless the step's first
  // evaluation, the row's, already gave them).
  auto startSubstep = [&](double t, const std::array<double, kAxles>& Ta, bool first_already_evaluated) {
    q0 = state.getQ();
    u0 = state.getU();
    if (!first_already_evaluated) {
      applied = Ta;
      evaluate(t, q0, u0, qdot0, udot0);
    }
  };
  auto heun = [&](double t, double hs, const std::array<double, kAxles>& Ta, const std::array<double, kAxles>& Tb,
                  bool first_already_evaluated) {
    startSubstep(t, Ta, first_already_evaluated);
    q_pred = q0 + hs * qdot0;
    u_pred = u0 + hs * udot0;
    applied = Tb;
    evaluate(t + hs, q_pred, u_pred, qdot1, udot1);
    state.updQ() = q0 + (0.5 * hs) * (qdot0 + qdot1);
    state.updU() = u0 + (0.5 * hs) * (udot0 + udot1);
    state.setTime(t + hs);
    mechanics->finishStep();
  };
  // Symplectic (semi-implicit) Euler: u from the start-of-step accelerations, q from the new u
  // through N(q) at the start (the state is realised there, so multiplyByN needs no realisation).
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  auto semiImplicitEuler = [&](double t, double hs, const std::array<double, kAxles>& Ta, bool first_already_evaluated) {
    startSubstep(t, Ta, first_already_evaluated);
    u_pred = u0 + hs * udot0;
    matter.multiplyByN(state, false, u_pred, qdot1);
    if (constant_speed) qdot1[train_q] = V0;
    state.updQ() = q0 + hs * qdot1;
    state.updU() = u_pred;
    state.setTime(t + hs);
    mechanics->finishStep();
  };
  // Simbody's own error-controlled integrators, stepping from one fixed step to the next with the
  // drive torque held at the step's mean (they cannot see a torque ramp inside the step).
  std::unique_ptr<SimTK::Integrator> simbody_integrator;
  if (sim.integrator == IntegratorChoice::RungeKuttaMerson)
    simbody_integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  else if (sim.integrator == IntegratorChoice::SemiExplicitEuler2)
    simbody_integrator = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  if (simbody_integrator) {
    simbody_integrator->setAccuracy(sim.integrator_accuracy);
    simbody_integrator->setMaximumStepSize(h);
    simbody_integrator->setAllowInterpolation(false);
    simbody_integrator->initialize(state);
  }
  auto simbodyStep = [&](double t, const std::array<double, kAxles>& Ta, const std::array<double, kAxles>& Tb) {
    const int simbody_steps_before = simbody_integrator->getNumStepsTaken();
    SimTK::State& advanced = simbody_integrator->updAdvancedState();
    for (int a = 0; a < kAxles; ++a) applied[a] = 0.5 * (Ta[a] + Tb[a]);
    mechanics->storeDriveState(advanced, applied, controller_state);
    simbody_integrator->reinitialize(SimTK::Stage::Dynamics, false);
    // stepTo returns at the start of the interval after a reinitialisation, then at t + h.
    for (int call = 0; simbody_integrator->getTime() < t + 0.5 * h; ++call) {
      const SimTK::Integrator::SuccessfulStepStatus status = simbody_integrator->stepTo(t + h);
      if (status == SimTK::Integrator::EndOfSimulation || call > 3)
        throw SimulationError("integrator " + std::string(integratorName(sim.integrator)) + " did not reach t = " +
                              messageNumber(t + h) + " s (it stopped at " + messageNumber(simbody_integrator->getTime()) +
                              " s: " + SimTK::Integrator::getSuccessfulStepStatusString(status) + ")");
    }
    substeps = simbody_integrator->getNumStepsTaken() - simbody_steps_before;
    state.updQ() = simbody_integrator->getState().getQ();
    state.updU() = simbody_integrator->getState().getU();
    state.setTime(t + h);
    mechanics->finishStep();
  };

  // The multirate scheme (model/multirate_wheelsets.h): the whole system is realised at the
  // end of each body step and for each kept row between; the wheelsets every step.
  MultirateWheelsets* const multirate =
      sim.integrator == IntegratorChoice::Multirate ? mechanics->multirateWheelsets() : nullptr;
  if (sim.integrator == IntegratorChoice::Multirate && !multirate)
    throw SimulationError("simulation.integrator 'multirate' is not available for this model");
  const int body_every = multirate ? sim.body_every_steps : 1;
  const long long kept_every = std::max(1, sink.rowsKeptEvery());
  SimTK::Vector udot_body_end(n_u);

  // The drive torque at the end of sub-step j of the step: a linear ramp from torque_start to torque_end.
  auto substepEndTorque = [&](int j, std::array<double, kAxles>& T) {
    for (int a = 0; a < kAxles; ++a) T[a] = torque_start[a] + (torque_end[a] - torque_start[a]) * (j + 1) / substeps;
  };

  for (long long n = 0; n <= steps; ++n) {
    const double t = n * h;
    // The named check only when some coordinate is not finite (it looks up every body's).
    if (!allFinite(state.getQ()) || !allFinite(state.getU())) mechanics->checkState(t);
    // Evaluate at the start of the step with the torques applied there: the row's signals.
    for (int a = 0; a < kAxles; ++a) torque_start[a] = drive->axleTorque_Nm(a);
    applied = torque_start;
    const bool row_kept = n % kept_every == 0 || n == steps;
    const bool body_step_start = n % body_every == 0;
    // The multirate scheme realises the whole system at the ends of its body steps (there the
    // row shows that realisation: the positions of the state, the slow bodies' forces and
    // accelerations at the speeds the scheme predicted for them) and for a kept row in between.
    const bool body_boundary = body_step_start || n == steps;
    const bool realised_here = !multirate || n == 0 || (row_kept && !body_boundary);
    if (realised_here) {
      q0 = state.getQ();
      u0 = state.getU();
      evaluate(t, q0, u0, qdot0, udot0);
    } else if (body_boundary) {
      udot0 = udot_body_end;
    }
    if (multirate) multirate->evaluate(t, state.getQ(), state.getU(), applied);
    if (n % sim.control_every_steps == 0 || n == steps) {
      const double V_true = carbodySpeed();  // the plant's: the power characteristic follows the motors
      notch = sc.notch.notchAt(t);
      effort_demand = plant.demandedEffort(notch, V_true);
      power_limited = sc.power_plant.curve.powerLimited(notch, V_true);
      // The controllers see the sensors: the radar's ground speed (the last valid one while it
      // is invalid) and the measured axle speeds times the nominal wheel radius.
      for (int a = 0; a < kAxles; ++a) true_omega[a] = axleSpin(a);
      sensed = &sensors->sample(t, V_true, true_omega);
      ControlInputs in;
      in.ground_speed_m_s = sensed->ground_speed_m_s;
      in.reference_torque_Nm = plant.referenceTorque();
      in.speed_floor_m_s = sim.creep_speed_floor_m_s;
      for (int a = 0; a < kAxles; ++a) in.wheel_speed_m_s[a] = sensed->wheel_speed_rad_s[a] * r;
      if (supervisor) {
        SupervisorInputs s;
        s.time_s = t;
        s.radar_speed_m_s = sensed->ground_speed_m_s;
        s.radar_valid = sensed->ground_speed_valid;
        s.axle_speed_m_s = in.wheel_speed_m_s;
        // The train's achievable acceleration: the motors' torques at the rail less the train's
        // resistance (the controller knows its consist), over the train's mass.
        double effort = 0.0;
        for (int a = 0; a < kAxles; ++a) effort += torque_start[a] / r;
        s.achievable_acceleration_m_s2 = (effort - mechanics->resistance_N()) / train_mass_kg;
        s.creep_target_max = *std::max_element(creep_target.begin(), creep_target.end());
        s.speed_floor_m_s = sim.creep_speed_floor_m_s;
        const SupervisorDecision& decision = supervisor->update(s);
        in.ground_speed_m_s = decision.ground_speed_m_s;
        in.use_slip_signal = decision.use_slip_signal;
        in.slip_signal = decision.slip_signal;
      }
      control_ground_speed = in.ground_speed_m_s;
      for (int a = 0; a < kAxles; ++a) {
        creep_target[a] = targets[a].at(in.ground_speed_m_s, mechanics->wheels()[2 * a].condition);
        in.creep_target[a] = creep_target[a];
      }
      if (sc.control.enabled) control->update(in, control_out);
      for (int a = 0; a < kAxles; ++a) {
        reduction[a] = control_out.reduction_Nm[a];
        redistribution[a] = control_out.redistribution_Nm[a];
        command[a] = plant.limitTorque(plant.referenceTorque() + reduction[a] + redistribution[a]);
      }
    }
    for (int a = 0; a < kAxles; ++a) reference_start[a] = plant.referenceTorque();
    captureControllerState();
    checkContact(t);
    // For the step starting now; Simbody's integrators control their own steps (the row then
    // shows how many internal steps the previous step took).
    if (!simbody_integrator) substeps = n == steps ? 1 : substepsNeeded(t);
    record(t, row_kept);
    if (n == steps) break;
    // Advance: the power plant's lag and the drive over the step (the drive sees the axle speeds
    // at its start), mechanics by Heun (sub-stepped if needed).
    plant.advance(effort_demand);
    for (int c = 0; c < control->controllers(); ++c) group_command[c] = command[control->groups()[c].front()];
    std::array<double, kAxles> omega{};
    for (int a = 0; a < kAxles; ++a) omega[a] = axleSpin(a);
    drive->advance(group_command.data(), omega.data(), h);
    for (int a = 0; a < kAxles; ++a) torque_end[a] = drive->axleTorque_Nm(a);
    if (simbody_integrator) {  // its own step control in place of the low-speed guard
      simbodyStep(t, torque_start, torque_end);
    } else if (multirate) {
      const int into = static_cast<int>(n % body_every);  // steps into the body step
      // After the first, a body step starts from the accelerations that ended the last one even
      // where a row was realised here: which rows are kept does not change the motion.
      if (body_step_start)
        multirate->beginBodyStep(std::min<long long>(body_every, steps - n) * h, state.getQ(), state.getU(),
                                 n == 0 ? udot0 : udot_body_end);
      SimTK::Vector& q = state.updQ();
      SimTK::Vector& u = state.updU();
      const double hs = h / substeps;
      std::array<double, kAxles> Ta = torque_start, Tb{};
      for (int j = 0; j < substeps; ++j) {
        substepEndTorque(j, Tb);
        multirate->advanceWheelsets(t + j * hs, into * h + j * hs, hs, Ta, Tb, j == 0, q, u);
        Ta = Tb;
      }
      state.setTime(t + h);
      if (into + 1 == body_every || n + 1 == steps) {  // the realisation at the body step's end
        q_pred = q;
        u_pred = u;
        applied = torque_end;
        evaluate(t + h, q_pred, u_pred, qdot1, udot_body_end);
        multirate->evaluate(t + h, q_pred, u_pred, torque_end, false);
        multirate->finishBodyStep(udot_body_end, state.updU());
      }
      mechanics->finishStep();
    } else {
      const double hs = h / substeps;
      std::array<double, kAxles> Ta = torque_start, Tb{};
      for (int j = 0; j < substeps; ++j) {
        substepEndTorque(j, Tb);
        if (sim.integrator == IntegratorChoice::SemiImplicitEuler)
          semiImplicitEuler(t + j * hs, hs, Ta, j == 0);
        else
          heun(t + j * hs, hs, Ta, Tb, j == 0);
        Ta = Tb;
      }
    }
    if (n % progress_every == 0) {
      if (monitor.cancel && monitor.cancel->load(std::memory_order_relaxed))
        throw RunCancelled("run cancelled at t = " + messageNumber(t) + " s");
      if (monitor.progress) monitor.progress(static_cast<double>(n) / steps);
    }
  }
  if (monitor.progress) monitor.progress(1.0);
  RunStatistics statistics{steps * h, steps, {}};
  sink.setAttribute("/control", "strategy_codes", "0 starting, 1 creep, 2 safety");
  if (supervisor) {
    // The switches: numeric attributes (time, from, to) and one text line per switch.
    std::vector<double> when, from, to;
    std::string lines;
    for (const StrategySwitch& s : supervisor->switches()) {
      when.push_back(s.time_s);
      from.push_back(static_cast<int>(s.from));
      to.push_back(static_cast<int>(s.to));
      char head[96];
      std::snprintf(head, sizeof head, "t = %.3f s: %s -> %s: ", s.time_s, strategyName(s.from), strategyName(s.to));
      lines += (lines.empty() ? "" : "\n") + std::string(head) + s.reason;
      statistics.report.push_back("strategy switch " + std::string(head) + s.reason);
    }
    if (supervisor->switches().empty()) statistics.report.push_back("strategy switches: none");
    sink.setAttribute("/control", "strategy_switches", lines.empty() ? std::string("none") : lines);
    sink.setAttribute("/control", "strategy_switch_count", {static_cast<double>(when.size())}, "1");
    if (!when.empty()) {
      sink.setAttribute("/control", "strategy_switch_time", when, "s");
      sink.setAttribute("/control", "strategy_switch_from", from, "1");
      sink.setAttribute("/control", "strategy_switch_to", to, "1");
    }
  }
  return statistics;
}

}  // namespace locosim
