// locosim — the parameters of the trailing train's leading wagon as the spatial model places it
// on the track (model/leading_wagon.h): bogie centre spacing, overhang of its coupler pivot
// ahead of the front bogie centre, coupler height and the draw bar's pivot-to-pivot length.
// Defaults typical of a heavy-haul wagon (docs/model.md, "Spatial model: the coupler").
// Body frame: x forward, y left, z up; SI units.
#pragma once

#include <limits>

namespace locosim {

struct LeadingWagonData {
  double bogie_centre_spacing_m = 10.0;  ///< between the bogie pivots [m]
  double overhang_m = 2.0;               ///< front bogie centre to the coupler pivot [m]
  /// Above the plane of the rails; NaN: the locomotive's coupler height.
  double coupler_height_m = std::numeric_limits<double>::quiet_NaN();
  /// Pivot to pivot of the coupled pair (two AAR type E couplers, about 0.85 m from pivot to
  /// pulling face each) [m]: the locomotive's end is its coupler point, the wagon's its pivot.
  double draw_bar_length_m = 1.7;
  /// The draw bar to this wagon is used only when the scenario has a `train.leading_wagon:`
  /// section; otherwise the coupler acts along the track at the coupler's chainage, as before.
  bool enabled = false;
};

}  // namespace locosim
