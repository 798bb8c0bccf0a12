// locosim — the multirate scheme of the planar full model (see multirate_wheelsets.h).
#include "model/multirate_wheelsets.h"

#include <stdexcept>

namespace locosim {

using SimTK::Vec3;

namespace {
// Element access without Simbody's per-element indirection (this runs several times per step).
const double* data(const SimTK::Vector& v) {
  if (!v.hasContiguousData()) throw std::logic_error("multirate scheme: a state vector is not contiguous");
  return v.getContiguousScalarData();
}
double* data(SimTK::Vector& v) {
  if (!v.hasContiguousData()) throw std::logic_error("multirate scheme: a state vector is not contiguous");
  return v.updContiguousScalarData();
}
}  // namespace

MultirateWheelsets::MultirateWheelsets(const LocomotiveDescription& description, const LocomotiveForces& forces,
                                       const std::array<PlanarBody, 9>& bodies, const Vec3& gravity, int coordinates)
    : description_(description), forces_(forces), bodies_(bodies) {
  std::vector<bool> fast(coordinates, false);
  for (int a = 0; a < kAxles; ++a) {
    const int body = LocomotiveDescription::wheelsetBody(a);
    const RigidBodyData& data = description.bodies()[body];
    // A wheelset's weight acts at its origin only if its centre of mass is there (a balanced,
    // spinning wheelset; its response is then the same at every spin angle).
    if (data.centre_of_mass.x != 0.0 || data.centre_of_mass.y != 0.0 || data.centre_of_mass.z != 0.0)
      throw std::invalid_argument("the multirate scheme needs each wheelset's centre of mass on its axle; " + data.link +
                                  "'s is off it");
    gravity_acceleration_[a] = bodies_[body].response * Vec3(0, data.mass_kg * gravity[0], data.mass_kg * gravity[2]);
    for (int k = 0; k < 3; ++k) fast[bodies_[body].index + k] = true;
  }
  for (int i = 0; i < coordinates; ++i)
    if (!fast[i]) slow_.push_back(i);
  q_start_.resize(coordinates);
  u_start_.resize(coordinates);
  udot_start_.resize(coordinates);
}

BodyMotion MultirateWheelsets::motion(int body, const double* q, const double* u) const {
  const int k = bodies_[body].index;
  BodyMotion m;
  m.X = SimTK::Transform(SimTK::Rotation(-q[k], SimTK::YAxis), Vec3(q[k + 1], 0, q[k + 2]));
  m.angular_velocity = Vec3(0, -u[k], 0);
  m.origin_velocity = Vec3(u[k + 1], 0, u[k + 2]);
  return m;
}

void MultirateWheelsets::evaluate(double t, const SimTK::Vector& q_vector, const SimTK::Vector& u_vector,
                                  const AxleTorques& torque, bool creep_slope) {
  const double* q = data(q_vector);
  const double* u = data(u_vector);
  std::array<double, kAxles> axle_x{};
  for (int a = 0; a < kAxles; ++a) axle_x[a] = q[bodies_[LocomotiveDescription::wheelsetBody(a)].index + 1];
  forces_.updateRailSurface(t, axle_x, u[bodies_[LocomotiveDescription::kCarbody].index + 1]);
  const std::array<BodyMotion, 2> bogie = {motion(LocomotiveDescription::bogieBody(0), q, u),
                                           motion(LocomotiveDescription::bogieBody(1), q, u)};
  reaction_ = {Vec3(0), Vec3(0)};
  for (int a = 0; a < kAxles; ++a) {
    const int body = LocomotiveDescription::wheelsetBody(a);
    const int b = description_.bogieOfAxle(a);
    const WheelsetWrenches w = forces_.wheelsetWrenches(a, t, motion(body, q, u), bogie[b], torque[a], creep_slope);
    // The generalized forces of a wrench about the origin: (−M_y, F_x, F_z); the response
    // matrices take (M_y, F_x, F_z) and carry the sign.
    acceleration_[a] = bodies_[body].response * planarWrench(w.on_wheelset) + gravity_acceleration_[a];
    reaction_[b] += planarWrench(w.on_bogie);
  }
}

void MultirateWheelsets::beginBodyStep(double H, const SimTK::Vector& q, const SimTK::Vector& u,
                                       const SimTK::Vector& udot) {
  H_ = H;
  q_start_ = q;
  u_start_ = u;
  udot_start_ = udot;
  reaction_start_ = reaction_;
  impulse_ = {Vec3(0), Vec3(0)};
}

void MultirateWheelsets::placeBodies(double tau, SimTK::Vector& q_vector, SimTK::Vector& u_vector) const {
  double* q = data(q_vector);
  double* u = data(u_vector);
  const double *q0 = data(q_start_), *u0 = data(u_start_), *a0 = data(udot_start_);
  for (const int i : slow_) {  // the velocity-Verlet path: a half kick, then the drift
    u[i] = u0[i] + tau * a0[i];
    q[i] = q0[i] + tau * (u0[i] + 0.5 * tau * a0[i]);
  }
}

void MultirateWheelsets::advanceWheelsets(double t, double tau, double hs, const AxleTorques& torque_start,
                                          const AxleTorques& torque_end, bool evaluated, SimTK::Vector& q_vector,
                                          SimTK::Vector& u_vector) {
  if (!evaluated) {
    placeBodies(tau, q_vector, u_vector);
    evaluate(t, q_vector, u_vector, torque_start);
  }
  double* q = data(q_vector);
  double* u = data(u_vector);
  // Heun (explicit trapezoidal rule): an Euler predictor, the rates at its end, their mean.
  std::array<Vec3, kAxles> q0, u0, a0;
  for (int a = 0; a < kAxles; ++a) {
    const int k = bodies_[LocomotiveDescription::wheelsetBody(a)].index;
    for (int j = 0; j < 3; ++j) {
      q0[a][j] = q[k + j];
      u0[a][j] = u[k + j];
      q[k + j] += hs * u[k + j];
      u[k + j] += hs * acceleration_[a][j];
    }
    a0[a] = acceleration_[a];
  }
  const std::array<Vec3, 2> r0 = reaction_;
  placeBodies(tau + hs, q_vector, u_vector);
  evaluate(t + hs, q_vector, u_vector, torque_end, false);  // the guard reads the slope at step starts
  for (int a = 0; a < kAxles; ++a) {
    const int k = bodies_[LocomotiveDescription::wheelsetBody(a)].index;
    for (int j = 0; j < 3; ++j) {
      q[k + j] = q0[a][j] + 0.5 * hs * (u0[a][j] + u[k + j]);
      u[k + j] = u0[a][j] + 0.5 * hs * (a0[a][j] + acceleration_[a][j]);
    }
  }
  for (int b = 0; b < 2; ++b) impulse_[b] += 0.5 * hs * (r0[b] + reaction_[b]);
}

void MultirateWheelsets::finishBodyStep(const SimTK::Vector& udot_end, SimTK::Vector& u_vector) {
  double* u = data(u_vector);
  const double *u0 = data(u_start_), *a0 = data(udot_start_), *a1 = data(udot_end);
  for (const int i : slow_) u[i] = u0[i] + 0.5 * H_ * (a0[i] + a1[i]);
  for (int b = 0; b < 2; ++b) {  // the bogies' reactions: the mean over the step for the trapezoid's
    const PlanarBody& bogie = bodies_[LocomotiveDescription::bogieBody(b)];
    const Vec3 du = bogie.response * (impulse_[b] - 0.5 * H_ * (reaction_start_[b] + reaction_[b]));
    for (int j = 0; j < 3; ++j) u[bogie.index + j] += du[j];
  }
}

}  // namespace locosim
