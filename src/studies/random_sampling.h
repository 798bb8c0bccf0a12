// locosim — reproducible random designs for studies of many runs (`locosim sweep`).
// Owns: uniform numbers in (0, 1) drawn from std::mt19937_64 (whose output sequence the C++
// standard fixes, so one seed gives the same numbers with every compiler and standard library;
// std::*_distribution is implementation-defined and is not used), the inverse distribution
// functions of the distributions a sweep file may name (uniform, normal with optional
// truncation, triangular), and the two designs over the unit hypercube: Monte Carlo (independent
// points) and Latin hypercube (each of the n equal strata of every dimension holds exactly one
// point; McKay, Beckman & Conover 1979).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace locosim {

/// Uniform numbers in the open interval (0, 1) with 53 random bits, and uniform integers.
class UnitUniformStream {
 public:
  explicit UnitUniformStream(std::uint64_t seed) : engine_(seed) {}
  /// (k + 0.5)·2⁻⁵³ for a uniform 53-bit k: never 0 or 1.
  double next();
  /// A uniform integer in [0, n) (n ≥ 1), by rejection, so without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
};

/// Φ⁻¹(p), the standard normal quantile, for p in (0, 1): Acklam's rational approximation
/// refined by one Halley step on erfc, relative error below 1e-13 over (1e-300, 1 − 1e-16).
double standardNormalQuantile(double p);
/// Φ(x) = erfc(−x/√2)/2.
double standardNormalCdf(double x);

/// A distribution a sweep draws a parameter from, by its inverse distribution function.
struct SampleDistribution {
  enum class Kind { Uniform, Normal, Triangular };
  Kind kind = Kind::Uniform;
  double low = 0.0, high = 1.0;  ///< uniform, triangular: the support; normal: the truncation (±inf: none)
  double mean = 0.0, std = 1.0;  ///< normal
  double mode = 0.5;             ///< triangular

  /// The value at cumulative probability u in (0, 1).
  double quantile(double u) const;
  /// e.g. "normal(mean 45, std 0.3)", "uniform[-2, 2]".
  std::string describe() const;
};

/// n points in d dimensions, [point][dimension], each coordinate in (0, 1).
using UnitDesign = std::vector<std::vector<double>>;
/// Independent uniform points (Monte Carlo).
UnitDesign monteCarloDesign(std::size_t points, std::size_t dimensions, std::uint64_t seed);
/// A Latin hypercube: in every dimension, point i lies in stratum π_d(i) of n equal strata,
/// π_d an independent random permutation, at a uniform position inside it.
UnitDesign latinHypercubeDesign(std::size_t points, std::size_t dimensions, std::uint64_t seed);

}  // namespace locosim
