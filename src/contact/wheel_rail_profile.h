// locosim — one wheel or rail profile (a lateral cross-section) as a smooth curve.
// Owns: reading a profile table (CSV `y_mm,z_mm`, models/profiles/), strict checks of the
// table, and the profile's height, slope and curvature at any lateral position by a natural
// cubic spline through the table's points.
// Profile frame (docs/wheel_rail_contact.md): the LEFT wheel or rail, y lateral (wheel: from
// the taping line; rail: from the rail's centre line), positive towards the field side; z up
// (wheel: z = r0 − r, the flange tip below; rail: 0 at the crown). SI inside; mm in the file.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace locosim {

class WheelRailProfile {
 public:
  /// Height, slope dz/dy and second derivative d²z/dy² at one lateral position.
  struct Point {
    double z_m = 0.0;
    double slope = 0.0;
    double second_1_per_m = 0.0;
  };

  /// Reads a profile table: '#' comment lines, then the header `y_mm,z_mm`, then one point a
  /// line. Throws ConfigError naming the file, the line and the bad value for anything else
  /// (unreadable file, wrong header, a non-number, a non-finite value, y not strictly
  /// increasing, fewer than 4 points).
  static WheelRailProfile fromCsv(const std::string& path);

  /// From points in metres (y strictly increasing, at least 4); `name` appears in errors.
  static WheelRailProfile fromPoints(std::vector<double> y_m, std::vector<double> z_m,
                                     std::string name);

  double yMin() const { return y_.front(); }
  double yMax() const { return y_.back(); }
  const std::vector<double>& knots() const { return y_; }
  const std::string& name() const { return name_; }

  /// The spline at y (clamped to the table's range: a caller must stay inside it).
  Point at(double y_m) const {
    const double y = std::clamp(y_m, y_.front(), y_.back());
    const std::size_t i = intervalOf(y);
    const double h = y_[i + 1] - y_[i];
    const double a = (y_[i + 1] - y) / h, b = (y - y_[i]) / h;
    Point p;
    p.z_m = a * z_[i] + b * z_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
    p.slope = (z_[i + 1] - z_[i]) / h + ((1.0 - 3.0 * a * a) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h / 6.0;
    p.second_1_per_m = a * m_[i] + b * m_[i + 1];
    return p;
  }
  double z(double y_m) const { return at(y_m).z_m; }
  /// The same height from the interval's cubic in powers of (y − y_i), within a few 10⁻¹⁷ m of
  /// at(y).z_m but not to the bit (for bounds that carry a margin); cheaper by at()'s divisions.
  double heightNear(double y_m) const {
    const double y = std::clamp(y_m, y_.front(), y_.back());
    const std::size_t i = intervalOf(y);
    const double t = y - y_[i];
    const double* c = &cubic_[4 * i];
    return c[0] + t * (c[1] + t * (c[2] + t * c[3]));
  }
  /// Signed curvature z''/(1 + z'²)^(3/2) [1/m]: positive where the profile bends upwards
  /// (a wheel's convex flange tip, a concave rail groove), negative on a convex rail crown.
  double curvature(double y_m) const;

 private:
  WheelRailProfile() = default;
  void buildSpline();
  void buildKnotIndex();
  /// The knot interval [y_i, y_i+1] the spline uses at y (y within the table): i = (the first
  /// knot above y) − 1, held to 0 … n − 2, as a binary search finds it, from the bin of y in
  /// O(1) (a bin is narrower than the closest knots, so the answer is its stored first knot
  /// above the bin's start or the next one; the two checks also absorb the bin's rounding).
  std::size_t intervalOf(double y) const {
    const double x = (y - y_.front()) * inverse_bin_width_;
    const double last_bin = static_cast<double>(first_knot_above_.size() - 1);
    std::size_t i = first_knot_above_[x > 0.0 ? static_cast<std::size_t>(std::min(x, last_bin)) : 0];  // NaN: bin 0
    while (i < y_.size() && y_[i] <= y) ++i;
    while (i > 0 && y_[i - 1] > y) --i;
    return std::clamp<std::size_t>(i, 1, y_.size() - 1) - 1;
  }

  std::string name_;
  std::vector<double> y_, z_, m_;  // knots, heights, second derivatives at the knots
  std::vector<std::size_t> first_knot_above_;  // per bin: the index of the first knot above the bin's start
  std::vector<double> cubic_;                  // per interval: the spline's coefficients of (y − y_i)^0…3
  double inverse_bin_width_ = 0.0;             // 1 / bin width [1/m]
};

}  // namespace locosim
