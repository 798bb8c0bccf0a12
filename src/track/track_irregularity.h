// locosim — track irregularities along the chainage: generated from a spectrum or read from a
// measured table, stored on a grid and evaluated anywhere by interpolation.
// Owns: the four components along the chainage s [m] of the designed track —
//   vertical    v = (z_L + z_R)/2  mean vertical profile of the two rails [m], z up,
//   lateral     a = (y_L + y_R)/2  mean lateral alignment [m], y left,
//   cross_level c = z_R − z_L      right minus left rail height [m], > 0 right rail high: the sign
//                                  of a designed cant h (track_frame.h, docs/track.md),
//   gauge       g                  gauge minus nominal gauge [m], > 0 wide,
// and the rails derived from them: z_L = v − c/2, z_R = v + c/2, y_L = a + g/2, y_R = a − g/2
// (a wide gauge moves the left rail to the left and the right rail to the right). Frames as in
// docs/track.md: x forward along s, y left, z up, in the track-following frame; the deviations
// are added to the designed rails' positions in that frame.
//
// Generation: sum of N harmonics per component, x(s) = Σ a_k·cos(Ω_k·s + φ_k), with Ω_k the
// mid-points of N equal bins tiling [2π/λ_max, 2π/λ_min], a_k = sqrt(2·S(Ω_k)·ΔΩ) and phases
// φ_k = 2π·u_k, u_k uniform in [0, 1) made from the top 53 bits of std::mt19937_64(seed) outputs
// (the standard fixes the engine's output; its distributions are implementation-defined and are
// not used). ΔΩ ≤ 2π/length, so the series does not repeat along the track. Phases are drawn for
// all four components in the order vertical, lateral, cross_level, gauge, N each, whether or not a
// component is switched on, so switching one off leaves the others unchanged.
// Interpolation: cubic Hermite with central-difference slopes (Catmull–Rom, C¹), one-sided
// slopes at the grid ends; outside the grid an error.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "track/irregularity_psd.h"

namespace locosim {

/// What to generate: band, grid and seed.
struct IrregularityGeneration {
  double wavelength_min_m = 1.0;    ///< shortest wavelength generated [m]
  double wavelength_max_m = 120.0;  ///< longest wavelength generated [m]
  double spacing_m = 0.25;          ///< grid spacing [m], at most wavelength_min_m / 4
  double length_m = 1000.0;         ///< grid from s = 0 to at least length_m [m]
  std::uint64_t seed = 0;
  std::array<bool, kIrregularityComponentCount> components = {true, true, true, true};
};

/// The four components at one chainage [m].
struct IrregularitySample {
  double vertical_m = 0.0, lateral_m = 0.0, cross_level_m = 0.0, gauge_m = 0.0;
};

/// The rails' deviations at one chainage [m]: vertical z up, lateral y left.
struct RailIrregularity {
  double left_vertical_m = 0.0, right_vertical_m = 0.0, left_lateral_m = 0.0, right_lateral_m = 0.0;
};

/// A uniform double in [0, 1) from the top 53 bits of a 64-bit engine output (platform independent).
double unitIntervalFromBits(std::uint64_t bits);

class TrackIrregularity {
 public:
  /// Generated from `spectrum`. Throws std::invalid_argument for a band, grid or length that is
  /// not valid (λ_min < 4·spacing, λ_max ≤ λ_min, more than 10⁷ grid points …).
  static TrackIrregularity generate(const IrregularitySpectrum& spectrum, const IrregularityGeneration& settings);
  /// From tabulated columns (chainage strictly increasing, at least 2 rows, all finite).
  /// Throws std::invalid_argument.
  static TrackIrregularity fromTable(std::vector<double> chainage_m,
                                     std::array<std::vector<double>, kIrregularityComponentCount> columns);
  /// Reads a measured CSV table: header `chainage_m,vertical_m,lateral_m,cross_level_m,gauge_m`,
  /// then one row per chainage (strictly increasing), values in metres with |value| ≤ 0.2 m;
  /// '#' comment lines and blank lines are skipped. Throws ConfigError naming file, line, column,
  /// value and what was expected.
  static TrackIrregularity readCsv(const std::string& path);

  /// This irregularity faded in: every grid value times w(s) = 0 before `from_m`, 1 after
  /// `from_m + length_m`, 3x² − 2x³ of x = (s − from_m)/length_m between (continuous with its
  /// slope), so a vehicle standing before `from_m` starts on the designed track. length_m ≤ 0:
  /// a step at from_m.
  TrackIrregularity fadedIn(double from_m, double length_m) const;

  /// Component `c` at chainage s [m] (cubic Hermite). Throws std::out_of_range off the grid.
  double value(IrregularityComponent c, double s) const;
  /// Its derivative d/ds [m/m].
  double slope(IrregularityComponent c, double s) const;
  IrregularitySample at(double s) const;
  RailIrregularity rails(double s) const;
  /// The rails' deviations and their slopes d/ds [m/m] at s, from one grid search (the spatial
  /// contact's once-per-wheelset evaluation). Throws std::out_of_range off the grid.
  void railsWithSlopes(double s, RailIrregularity& deviation, RailIrregularity& slope) const;

  const std::vector<double>& chainage() const { return chainage_; }
  const std::vector<double>& series(IrregularityComponent c) const { return columns_[static_cast<std::size_t>(c)]; }
  double startChainage() const { return chainage_.front(); }
  double endChainage() const { return chainage_.back(); }
  /// Number of harmonics per component (0 for a table).
  std::size_t harmonicCount() const { return harmonic_count_; }

  /// The column header of the CSV format (readCsv, `locosim irregularity`).
  static const char* csvHeader();

 private:
  std::size_t interval(double s) const;  // i with chainage_[i] ≤ s ≤ chainage_[i+1]
  double nodeSlope(std::size_t column, std::size_t i) const;

  std::vector<double> chainage_;
  std::array<std::vector<double>, kIrregularityComponentCount> columns_;
  std::size_t harmonic_count_ = 0;
};

}  // namespace locosim
