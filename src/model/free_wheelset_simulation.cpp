// locosim — one free wheelset rolling on straight track, in Simbody.
#include "model/free_wheelset_simulation.h"

#include <Simbody.h>

#include <chrono>
#include <cmath>

namespace locosim {

namespace {

// The default track frame: straight, level track along x from the origin.
TrackFrame straightTrackAtOrigin() { return TrackFrame{}; }

// The rails' forces on the wheelset body, applied at its centre (force and moment in ground).
class RailForces : public SimTK::Force::Custom::Implementation {
 public:
  RailForces(const SimTK::MobilizedBody& body, const WheelsetContactTable& table,
             const WheelsetContactSettings& settings, const std::array<PolachFriction, 2>& friction)
      : body_(body), table_(table), settings_(settings), friction_(friction), track_(straightTrackAtOrigin()) {}

  WheelsetContactResult evaluate(const SimTK::State& state) const {
    WheelsetMotion m;
    const SimTK::Transform& X = body_.getBodyTransform(state);
    const SimTK::SpatialVec& V = body_.getBodyVelocity(state);
    m.position = X.p();
    m.rotation = X.R();
    m.angular_velocity = V[0];
    m.velocity = V[1];
    return wheelsetRailContact(m, track_, table_, settings_, friction_);
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const WheelsetContactResult r = evaluate(state);
    body_forces[body_.getMobilizedBodyIndex()] += SimTK::SpatialVec(r.moment_about_centre, r.force);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody body_;
  const WheelsetContactTable& table_;
  WheelsetContactSettings settings_;
  std::array<PolachFriction, 2> friction_;
  TrackFrame track_;
};

}  // namespace

FreeWheelsetRun simulateFreeWheelset(const WheelsetContactTable& table, const FreeWheelsetSettings& s) {
  TableEntry centred, start;
  table.lookup(0.0, centred);
  table.lookup(s.initial_lateral_m, start);
  WheelsetContactSettings contact = s.contact;
  const double static_load = 0.5 * s.mass_kg * s.gravity_m_s2;
  for (int side = 0; side < 2; ++side) {
    contact.vertical_offset_m[side] = staticOffset(table, side, static_load, centred.axle_height_m);
  }
  const double r0 = 0.5 * (centred.points[0][0].rolling_radius_m + centred.points[1][0].rolling_radius_m);

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, 0, -s.gravity_m_s2));
  const SimTK::Body::Rigid body_info(SimTK::MassProperties(
      s.mass_kg, SimTK::Vec3(0),
      SimTK::Inertia(s.roll_yaw_inertia_kg_m2, s.spin_inertia_kg_m2, s.roll_yaw_inertia_kg_m2)));
  SimTK::MobilizedBody::Free wheelset(matter.Ground(), SimTK::Transform(), body_info, SimTK::Transform());
  auto* rails = new RailForces(wheelset, table, contact, s.friction);
  SimTK::Force::Custom rail_force(forces, rails);

  SimTK::State state = system.realizeTopology();
  const SimTK::Rotation R(start.roll_rad, SimTK::XAxis);
  wheelset.setQToFitTransform(state, SimTK::Transform(R, SimTK::Vec3(0.0, s.initial_lateral_m, start.axle_height_m)));
  wheelset.setUToFitVelocity(state, SimTK::SpatialVec((s.speed_m_s / r0) * R.y(), SimTK::Vec3(s.speed_m_s, 0, 0)));

  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(s.accuracy);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);

  FreeWheelsetRun run;
  const auto wall_start = std::chrono::steady_clock::now();
  auto record = [&](const SimTK::State& st) {
    system.realize(st, SimTK::Stage::Velocity);
    const WheelsetContactResult r = rails->evaluate(st);
    FreeWheelsetSample x;
    x.time_s = st.getTime();
    x.x_m = wheelset.getBodyOriginLocation(st)[0];
    x.y_m = r.lateral_displacement_m;
    x.yaw_rad = r.yaw_rad;
    x.roll_rad = r.roll_rad;
    x.height_m = r.height_m;
    x.speed_m_s = wheelset.getBodyOriginVelocity(st)[0];
    x.Q_left_N = r.wheels[0].Q_N;
    x.Q_right_N = r.wheels[1].Q_N;
    x.lateral_force_N = r.force[1];
    run.samples.push_back(x);
  };
  record(integrator.getState());
  const long samples = std::lround(s.duration_s / s.sample_period_s);
  for (long i = 1; i <= samples; ++i) {
    stepper.stepTo(static_cast<double>(i) * s.sample_period_s);
    record(integrator.getState());
  }
  run.steps = integrator.getNumStepsTaken();
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

}  // namespace locosim
