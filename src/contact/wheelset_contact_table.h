// locosim — the pre-computed rigid contact table of one wheelset for run time
// (docs/wheel_rail_contact.md, "Contact forces of a moving wheelset").
// Owns: building, once per run, the table of ContactGeometry::solve over the lateral
// displacement y on a uniform grid, with each contact point's Hertz constant (N = K·δ^1.5),
// patch semi-axes at a reference load and Kalker's coefficients; and the O(1) lookup that
// interpolates it at any y. Track frame: x forward, y left, z up, z = 0 at the rail tops,
// origin on the track centre line. SI units.
#pragma once

#include <array>
#include <vector>

#include "contact/contact_table.h"
#include "contact/hertz_contact.h"
#include "contact/kalker_coefficients.h"

namespace locosim {

/// One contact point of one wheel at one table entry (rigid geometry).
struct TableContactPoint {
  bool present = false;
  double track_y_m = 0, track_z_m = 0;  ///< contact point on the rail, track frame (y left, z up, 0 at rail tops)
  double axle_offset_m = 0;         ///< lateral distance along the axle from the wheelset centre to the point, + left [m]
  double rolling_radius_m = 0;
  double contact_angle_rad = 0;     ///< ContactGeometry's convention (+ towards the flange)
  double gap_m = 0;                 ///< rigid vertical gap at this entry (0 for the first point)
  double wheel_profile_y_m = 0, rail_profile_y_m = 0;
  double hertz_constant = 0;        ///< N = hertz_constant·δ^1.5, δ = approach along the normal [N/m^1.5]
  double semi_axis_a_m = 0, semi_axis_b_m = 0;  ///< at the table's reference load
  KalkerCoefficients kalker;        ///< from a/b (independent of load)
};

/// The wheelset at one lateral displacement.
struct TableEntry {
  double lateral_displacement_m = 0, roll_rad = 0, axle_height_m = 0, delta_r_m = 0;
  std::array<std::array<TableContactPoint, 2>, 2> points;  ///< [side 0 = left, 1 = right][0 first, 1 second]
};

class WheelsetContactTable {
 public:
  /// Solves the rigid contact at y = −half_range … +half_range in steps of `step_m` (the
  /// step is adjusted so that the range holds a whole number of steps). Throws ConfigError
  /// for a non-positive range, step or load, SimulationError where the contact search fails.
  WheelsetContactTable(const ContactGeometry& geometry, double half_range_m = 0.015, double step_m = 5e-5,
                       double reference_load_N = 1.1e5, const HertzMaterial& material = {});

  /// Interpolated at y: roll, height, delta_r linearly; each contact point linearly where the
  /// point is present at both neighbours and moves < 1 mm on the wheel between them, else the
  /// nearer entry's point. False if |y| > half range.
  bool lookup(double lateral_displacement_m, TableEntry& out) const;
  /// The same for one wheel's two points only (`side` 0 left, 1 right), as lookup gives them.
  bool lookupPoints(double lateral_displacement_m, int side, std::array<TableContactPoint, 2>& out) const;

  double halfRange_m() const { return half_range_m_; }
  double step_m() const { return step_m_; }
  double referenceLoad_N() const { return reference_load_N_; }
  const std::vector<TableEntry>& entries() const { return entries_; }
  /// A contact point found at run time (ContactGeometry::pointsAt) with its Hertz and Kalker data
  /// at the table's reference load, as the table's own points have them; side 0 left, 1 right.
  TableContactPoint describe(const ContactPoint& point, int side) const;
  /// The profile pair and its placement the table was built from (for exact gaps at a pose).
  const ContactGeometry& geometry() const { return geometry_; }
  /// Wall time the constructor took [s].
  double buildTime_s() const { return build_time_s_; }

  /// Patch semi-axes at normal load N from the reference ones (a, b ∝ N^(1/3)).
  static void semiAxesAt(const TableContactPoint& p, double reference_load_N, double load_N, double& a, double& b);

 private:
  /// The entries i and i + 1 around y and the fraction t of the way from one to the other.
  void bracket(double y, std::size_t& i, double& t) const;
  /// One side's points between entries i and i + 1 at fraction t.
  void interpolatePoints(std::size_t i, double t, int side, std::array<TableContactPoint, 2>& out) const;

  ContactGeometry geometry_;
  HertzMaterial material_;
  std::vector<TableEntry> entries_;
  double half_range_m_ = 0.0, step_m_ = 0.0, reference_load_N_ = 0.0, build_time_s_ = 0.0;
};

}  // namespace locosim
