// locosim — the pre-computed rigid contact table of one wheelset and its interpolation
// (docs/wheel_rail_contact.md, "Contact forces of a moving wheelset").
#include "contact/wheelset_contact_table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace locosim {

namespace {

constexpr double kMaxInterpolatedMove_m = 1e-3;  // a point moving further on the wheel has jumped
constexpr double kMinLateralToRolling = 0.05;    // B ≥ 0.05·A: a near-conformal point kept Hertzian
constexpr double kMinAOverB = 0.1, kMaxAOverB = 10.0;  // the range of Kalker's table

// The Hertz data of one point at the reference load.
void addHertz(const ContactPoint& p, double reference_load_N, const HertzMaterial& material,
              TableContactPoint& out) {
  RelativeCurvatures c = wheelRailCurvatures(p.wheel_rolling_curvature_1_per_m,
                                             p.wheel_lateral_curvature_1_per_m,
                                             p.rail_lateral_curvature_1_per_m);
  c.B_1_per_m = std::max(c.B_1_per_m, kMinLateralToRolling * c.A_1_per_m);
  const HertzPatch patch = hertzContact(c, reference_load_N, material);
  out.semi_axis_a_m = patch.semi_axis_a_m;
  out.semi_axis_b_m = patch.semi_axis_b_m;
  out.hertz_constant = reference_load_N / std::pow(patch.approach_m, 1.5);
  const double ratio = std::clamp(patch.semi_axis_a_m / patch.semi_axis_b_m, kMinAOverB, kMaxAOverB);
  out.kalker = kalkerCoefficients(ratio, material.poisson_ratio);
}

TableContactPoint tablePoint(const ContactPoint& p, int side, double taping_half_spacing_m,
                             double reference_load_N, const HertzMaterial& material) {
  TableContactPoint out;
  if (!p.present) return out;
  out.present = true;
  out.track_y_m = p.track_y_m;
  out.track_z_m = p.track_z_m;
  out.axle_offset_m = side * (taping_half_spacing_m + p.wheel_profile_y_m);
  out.rolling_radius_m = p.rolling_radius_m;
  out.contact_angle_rad = p.contact_angle_rad;
  out.gap_m = p.gap_m;
  out.wheel_profile_y_m = p.wheel_profile_y_m;
  out.rail_profile_y_m = p.rail_profile_y_m;
  addHertz(p, reference_load_N, material, out);
  return out;
}

TableContactPoint blend(const TableContactPoint& p, const TableContactPoint& q, double t) {
  auto mix = [t](double a, double b) { return a + t * (b - a); };
  TableContactPoint r;
  r.present = true;
  r.track_y_m = mix(p.track_y_m, q.track_y_m);
  r.track_z_m = mix(p.track_z_m, q.track_z_m);
  r.axle_offset_m = mix(p.axle_offset_m, q.axle_offset_m);
  r.rolling_radius_m = mix(p.rolling_radius_m, q.rolling_radius_m);
  r.contact_angle_rad = mix(p.contact_angle_rad, q.contact_angle_rad);
  r.gap_m = mix(p.gap_m, q.gap_m);
  r.wheel_profile_y_m = mix(p.wheel_profile_y_m, q.wheel_profile_y_m);
  r.rail_profile_y_m = mix(p.rail_profile_y_m, q.rail_profile_y_m);
  r.hertz_constant = mix(p.hertz_constant, q.hertz_constant);
  r.semi_axis_a_m = mix(p.semi_axis_a_m, q.semi_axis_a_m);
  r.semi_axis_b_m = mix(p.semi_axis_b_m, q.semi_axis_b_m);
  r.kalker.c11 = mix(p.kalker.c11, q.kalker.c11);
  r.kalker.c22 = mix(p.kalker.c22, q.kalker.c22);
  r.kalker.c23 = mix(p.kalker.c23, q.kalker.c23);
  return r;
}

}  // namespace

WheelsetContactTable::WheelsetContactTable(const ContactGeometry& geometry, double half_range_m,
                                           double step_m, double reference_load_N,
                                           const HertzMaterial& material)
    : geometry_(geometry), material_(material), reference_load_N_(reference_load_N) {
  const auto start = std::chrono::steady_clock::now();
  if (!(half_range_m > 0.0) || !(step_m > 0.0) || !(step_m <= half_range_m) || !(reference_load_N > 0.0)) {
    std::ostringstream msg;
    msg << "wheelset contact table: half range " << half_range_m << " m, step " << step_m
        << " m, reference load " << reference_load_N
        << " N; expected a positive half range, a positive step not above it and a positive load";
    throw ConfigError(msg.str());
  }
  const long steps = std::max(1L, std::lround(2.0 * half_range_m / step_m));
  half_range_m_ = half_range_m;
  step_m_ = 2.0 * half_range_m / static_cast<double>(steps);
  const double B = geometry.geometry().tapingLineHalfSpacing();
  entries_.resize(static_cast<std::size_t>(steps + 1));
  // From the centre outwards, each entry warm-started from its inner neighbour (outwards the
  // contact search's lowest rigid pose is followed; ContactGeometry::solve(y, nearby)).
  std::vector<ContactState> states(entries_.size());
  const long centre = steps / 2;
  auto fill = [&](long i, const ContactState* inner) {
    const double y = -half_range_m + static_cast<double>(i) * step_m_;
    const ContactState st = inner ? geometry.solve(y, *inner) : geometry.solve(y);
    states[static_cast<std::size_t>(i)] = st;
    TableEntry& e = entries_[static_cast<std::size_t>(i)];
    e.lateral_displacement_m = y;
    e.roll_rad = st.roll_rad;
    e.axle_height_m = st.axle_height_m;
    e.delta_r_m = st.delta_r_m;
    e.points[0][0] = tablePoint(st.left.first, +1, B, reference_load_N, material);
    e.points[0][1] = tablePoint(st.left.second, +1, B, reference_load_N, material);
    e.points[1][0] = tablePoint(st.right.first, -1, B, reference_load_N, material);
    e.points[1][1] = tablePoint(st.right.second, -1, B, reference_load_N, material);
  };
  fill(centre, nullptr);
  for (long i = centre + 1; i <= steps; ++i) fill(i, &states[static_cast<std::size_t>(i - 1)]);
  for (long i = centre - 1; i >= 0; --i) fill(i, &states[static_cast<std::size_t>(i + 1)]);
  build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void WheelsetContactTable::bracket(double y, std::size_t& i, double& t) const {
  const double x = (y + half_range_m_) / step_m_;
  i = static_cast<std::size_t>(std::clamp(std::floor(x), 0.0, static_cast<double>(entries_.size() - 2)));
  t = std::clamp(x - static_cast<double>(i), 0.0, 1.0);
}

void WheelsetContactTable::interpolatePoints(std::size_t i, double t, int side,
                                             std::array<TableContactPoint, 2>& out) const {
  const TableEntry& p = entries_[i];
  const TableEntry& q = entries_[i + 1];
  const TableEntry& nearer = t < 0.5 ? p : q;
  for (int k = 0; k < 2; ++k) {
    const TableContactPoint& a = p.points[side][k];
    const TableContactPoint& b = q.points[side][k];
    if (a.present && b.present && std::abs(a.wheel_profile_y_m - b.wheel_profile_y_m) < kMaxInterpolatedMove_m) {
      out[k] = blend(a, b, t);
    } else {
      out[k] = nearer.points[side][k];
    }
  }
}

bool WheelsetContactTable::lookup(double y, TableEntry& out) const {
  if (!(std::abs(y) <= half_range_m_)) return false;
  std::size_t i = 0;
  double t = 0.0;
  bracket(y, i, t);
  const TableEntry& p = entries_[i];
  const TableEntry& q = entries_[i + 1];
  out.lateral_displacement_m = y;
  out.roll_rad = p.roll_rad + t * (q.roll_rad - p.roll_rad);
  out.axle_height_m = p.axle_height_m + t * (q.axle_height_m - p.axle_height_m);
  out.delta_r_m = p.delta_r_m + t * (q.delta_r_m - p.delta_r_m);
  for (int side = 0; side < 2; ++side) interpolatePoints(i, t, side, out.points[side]);
  return true;
}

bool WheelsetContactTable::lookupPoints(double y, int side, std::array<TableContactPoint, 2>& out) const {
  if (!(std::abs(y) <= half_range_m_)) return false;
  std::size_t i = 0;
  double t = 0.0;
  bracket(y, i, t);
  interpolatePoints(i, t, side, out);
  return true;
}

TableContactPoint WheelsetContactTable::describe(const ContactPoint& point, int side) const {
  return tablePoint(point, side == 0 ? 1 : -1, geometry_.geometry().tapingLineHalfSpacing(), reference_load_N_, material_);
}

void WheelsetContactTable::semiAxesAt(const TableContactPoint& p, double reference_load_N, double load_N,
                                      double& a, double& b) {
  const double scale = load_N > 0.0 && reference_load_N > 0.0 ? std::cbrt(load_N / reference_load_N) : 0.0;
  a = p.semi_axis_a_m * scale;
  b = p.semi_axis_b_m * scale;
}

}  // namespace locosim
