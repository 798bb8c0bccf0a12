// locosim — Hertz elliptic contact (Johnson 1985, §4.2).
#include "contact/hertz_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/errors.h"

namespace locosim {

namespace {

const double kPi = std::acos(-1.0);

// K(e) − E(e) over e², with its series below e = 1e-3 (cancellation): π/4·(1 + 3e²/8).
double kMinusEOverE2(double e) {
  if (e < 1e-3) return 0.25 * kPi * (1.0 + 0.375 * e * e);
  return (std::comp_ellint_1(e) - std::comp_ellint_2(e)) / (e * e);
}

// B'/A' (larger over smaller relative curvature) of an ellipse with minor/major ratio k:
// [(1/k²)·E(e) − K(e)] / [K(e) − E(e)] (Johnson eq. 4.39/4.40 divided).
double curvatureRatio(double k) {
  const double e = std::sqrt(std::max(0.0, 1.0 - k * k));
  if (e < 1e-3) return 1.0 + 0.75 * e * e;  // series in e², K − E cancels below 1e-3
  const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  return (E / (k * k) - K) / (K - E);
}

// A bracket (below, above) of ln k where curvatureRatio(k) = ratio, found by the secant method
// from Hertz's k ≈ ratio^(−2/3) and kept only if the ratio is clearly larger at `below` and
// clearly smaller at `above` (by far more than the integrals' rounding, so that every ln k
// outside it compares as the falling curvatureRatio says); (−inf, +inf) otherwise, and for a
// ratio within 10⁻⁴ of 1 (whose root lies near the series branch of curvatureRatio).
std::pair<double, double> rootBracket(double ratio) {
  constexpr double kHalfWidth = 1e-10;  // of the bracket in ln k
  constexpr double kClear = 1e-12;      // relative margin of the ratio at its ends
  const std::pair<double, double> none{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  auto excess = [ratio](double x) { return curvatureRatio(std::exp(x)) - ratio; };
  if (!(ratio > 1.0 + 1e-4) || !std::isfinite(ratio)) return none;
  double x0 = -(2.0 / 3.0) * std::log(ratio), x1 = 0.98 * x0;
  double f0 = excess(x0), f1 = excess(x1);
  for (int it = 0; it < 30 && std::abs(x1 - x0) > 0.1 * kHalfWidth && f1 != f0 && std::isfinite(f1); ++it) {
    const double x2 = std::min(-1e-300, x1 - f1 * (x1 - x0) / (f1 - f0));
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = excess(x1);
  }
  const double below = x1 - kHalfWidth, above = x1 + kHalfWidth;
  if (!(above < 0.0) || !(excess(below) > kClear * ratio) || !(excess(above) < -kClear * ratio)) return none;
  return {below, above};
}

}  // namespace

double HertzMaterial::contactModulus() const {
  return youngs_modulus_Pa / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

RelativeCurvatures wheelRailCurvatures(double wheel_rolling, double wheel_lateral,
                                       double rail_lateral, double rail_rolling) {
  return RelativeCurvatures{0.5 * (wheel_rolling + rail_rolling),
                            0.5 * (wheel_lateral - rail_lateral)};
}

HertzPatch hertzContact(const RelativeCurvatures& c, double N, const HertzMaterial& m) {
  if (!(c.A_1_per_m > 0.0) || !(c.B_1_per_m > 0.0) || !std::isfinite(c.A_1_per_m) ||
      !std::isfinite(c.B_1_per_m)) {
    std::ostringstream msg;
    msg << "Hertz contact: relative curvatures A = " << c.A_1_per_m << " 1/m, B = "
        << c.B_1_per_m << " 1/m; both must be positive (conformal or flat contact is not Hertzian)";
    throw SimulationError(msg.str());
  }
  if (!(m.youngs_modulus_Pa > 0.0) || !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5)) {
    throw ConfigError("Hertz contact: Young's modulus must be positive and -1 < ν < 0.5");
  }
  HertzPatch p;
  if (!(N > 0.0)) return p;
  const double Ap = std::min(c.A_1_per_m, c.B_1_per_m);  // along the major axis
  const double Bp = std::max(c.A_1_per_m, c.B_1_per_m);
  const double ratio = Bp / Ap;
  // Minor/major ratio k in (0, 1]: curvatureRatio(k) decreases from ∞ to 1; bisection in ln k.
  double k = 1.0;
  if (ratio > 1.0 + 1e-14) {
    const auto [below, above] = rootBracket(ratio);
    double lo = std::log(1e-8), hi = 0.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      // Outside the bracket of the root the comparison's outcome is known (curvatureRatio falls
      // with k); only the midpoints inside it need the elliptic integrals.
      const bool larger = mid <= below ? true : mid >= above ? false : curvatureRatio(std::exp(mid)) > ratio;
      (larger ? lo : hi) = mid;
    }
    k = std::exp(0.5 * (lo + hi));
  }
  const double e = std::sqrt(std::max(0.0, 1.0 - k * k));
  const double Es = m.contactModulus();
  // Ap = 3N (K − E) / (2π E* e² a³)  →  a³ = 3N·[(K − E)/e²] / (2π E* Ap).
  const double major = std::cbrt(3.0 * N * kMinusEOverE2(e) / (2.0 * kPi * Es * Ap));
  const double minor = k * major;
  p.eccentricity = e;
  p.max_pressure_Pa = 3.0 * N / (2.0 * kPi * major * minor);
  p.approach_m = p.max_pressure_Pa * minor / Es * std::comp_ellint_1(e);
  // The major axis lies along the direction of the smaller relative curvature.
  if (c.A_1_per_m <= c.B_1_per_m) {
    p.semi_axis_a_m = major;
    p.semi_axis_b_m = minor;
  } else {
    p.semi_axis_a_m = minor;
    p.semi_axis_b_m = major;
  }
  return p;
}

}  // namespace locosim
