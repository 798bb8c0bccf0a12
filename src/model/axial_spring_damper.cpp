// locosim — axial spring–damper elements (see axial_spring_damper.h).
#include "model/axial_spring_damper.h"

namespace locosim {

using SimTK::SpatialVec;
using SimTK::Vec3;

std::vector<AxialSpringDamperElement> axialSpringDamperElements(const LocomotiveDescription& description) {
  const auto& data = description.bodies();
  auto station = [&](int body, const Point3& p) {
    const Point3& o = data[body].origin;
    return Vec3(p.x - o.x, p.y - o.y, p.z - o.z);
  };
  auto spins = [](int body) { return body >= LocomotiveDescription::wheelsetBody(0); };
  std::vector<AxialSpringDamperElement> elements;
  for (const AxialSpringDamper& s : description.springs()) {
    const int axis = s.axis == AxialSpringDamper::Axis::X ? 0 : 2;
    const double rest = axis == 0 ? s.point_b.x - s.point_a.x : s.point_b.z - s.point_a.z;
    elements.push_back({s.body_a, s.body_b, station(s.body_a, s.point_a), station(s.body_b, s.point_b), axis, rest,
                        s.stiffness_N_per_m, s.damping_Ns_per_m, s.preload_N, spins(s.body_a), spins(s.body_b)});
  }
  return elements;
}

ElementWrenches axialSpringDamperWrenches(const AxialSpringDamperElement& s, const BodyMotion& a, const BodyMotion& b) {
  const Vec3 ra = a.X.R() * s.station_a, rb = b.X.R() * s.station_b;  // stations from the body origins
  const Vec3 pa = a.X.p() + ra, pb = b.X.p() + rb;
  const Vec3 va = a.origin_velocity + a.angular_velocity % ra, vb = b.origin_velocity + b.angular_velocity % rb;
  ElementWrenches out;
  Vec3 F(0);
  if (!s.axis_in_body_a) {
    out.deflection = (pb[s.axis] - pa[s.axis]) - s.rest;
    out.deflection_rate = vb[s.axis] - va[s.axis];
    out.force = s.preload - s.stiffness * out.deflection - s.damping * out.deflection_rate;
    F[s.axis] = out.force;
  } else {
    const Vec3 e = a.X.R().col(s.axis).asVec3();
    out.deflection = ~(pb - pa) * e - s.rest;
    out.deflection_rate = ~(vb - va) * e + ~(pb - pa) * (a.angular_velocity % e);
    double stretch = out.deflection;
    if (s.clearance > 0.0)
      stretch = stretch > s.clearance ? stretch - s.clearance : stretch < -s.clearance ? stretch + s.clearance : 0.0;
    out.force = s.preload - s.stiffness * stretch - s.damping * out.deflection_rate;
    F = out.force * e;
  }
  // The couple of the two end forces, carried by the element's end fixings into the bodies.
  const Vec3 couple = -((pb - pa) % F);
  const double share_a = s.a_spins ? 0.0 : s.b_spins ? 1.0 : 0.5;
  out.on_b = SpatialVec(rb % F + (1.0 - share_a) * couple, F);
  out.on_a = SpatialVec(ra % (-F) + share_a * couple, -F);
  return out;
}

BodyKinematics::BodyKinematics(const std::vector<SimTK::MobilizedBody>& bodies, const SimTK::State& state) {
  for (std::size_t i = 0; i < bodies.size() && i < X.size(); ++i) {
    X[i] = bodies[i].getBodyTransform(state);
    w[i] = bodies[i].getBodyAngularVelocity(state);
    v[i] = bodies[i].getBodyOriginVelocity(state);
  }
}

ElementReading applyAxialSpringDamper(const AxialSpringDamperElement& s, const BodyKinematics& k,
                                      const std::vector<SimTK::MobilizedBody>& bodies,
                                      SimTK::Vector_<SimTK::SpatialVec>& forces) {
  const ElementWrenches e = axialSpringDamperWrenches(s, {k.X[s.body_a], k.w[s.body_a], k.v[s.body_a]},
                                                      {k.X[s.body_b], k.w[s.body_b], k.v[s.body_b]});
  forces[bodies[s.body_a].getMobilizedBodyIndex()] += e.on_a;
  forces[bodies[s.body_b].getMobilizedBodyIndex()] += e.on_b;
  return elementReading(s, e);
}

}  // namespace locosim
