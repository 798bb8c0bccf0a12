// Tests of the irregularity generator and the measured table (track/track_irregularity.h):
// determinism per seed; the generated series' spectrum, estimated in the test by a Hann-windowed
// periodogram (an FFT written here) averaged over seeds, against the target in 1/3-octave bins
// (±20 % within the band, < 1 % of the target outside it); the variance against the integral of
// the spectrum over the band (Parseval); the cubic interpolation against polynomials; the rails'
// relations; and the CSV reader's errors (file, line, column, value, expected).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/errors.h"
#include "track/irregularity_psd.h"
#include "track/track_irregularity.h"

namespace locosim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
using C = IrregularityComponent;

/// In-place radix-2 FFT (size a power of two).
void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = -kTwoPi / static_cast<double>(len);
    const std::complex<double> wl(std::cos(angle), std::sin(angle));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0);
      for (std::size_t j = 0; j < len / 2; ++j) {
        const auto u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

/// One-sided periodogram density [m²/(rad/m)] of the first `n` samples at spacing ds (Hann
/// window); entry j is at Ω_j = j·2π/(n·ds).
std::vector<double> periodogram(const std::vector<double>& x, std::size_t n, double ds) {
  std::vector<std::complex<double>> a(n);
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += x[i] / static_cast<double>(n);
  double w2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(i) / static_cast<double>(n));
    a[i] = w * (x[i] - mean);
    w2 += w * w;
  }
  fft(a);
  std::vector<double> p(n / 2 + 1);
  for (std::size_t j = 0; j < p.size(); ++j) p[j] = 2.0 * ds * std::norm(a[j]) / w2 / kTwoPi;
  return p;
}

/// Σ P·ΔΩ over the periodogram bins with Ω in [lo, hi).
double bandPower(const std::vector<double>& p, double d_omega, double lo, double hi) {
  double sum = 0.0;
  for (std::size_t j = 1; j < p.size(); ++j) {
    const double w = static_cast<double>(j) * d_omega;
    if (w >= lo && w < hi) sum += p[j] * d_omega;
  }
  return sum;
}

/// ∫ S dΩ over [lo, hi] by the trapezoid rule on a fine logarithmic grid.
double targetPower(const IrregularitySpectrum& s, C c, double lo, double hi) {
  const int n = 4000;
  double sum = 0.0, prev = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(i) / n);
    const double f = s.density(c, w);
    if (i > 0) {
      const double w0 = lo * std::pow(hi / lo, static_cast<double>(i - 1) / n);
      sum += 0.5 * (f + prev) * (w - w0);
    }
    prev = f;
  }
  return sum;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0, sq = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  for (double v : x) sq += (v - mean) * (v - mean) / static_cast<double>(x.size());
  return sq;
}

constexpr std::size_t kRecord = 16384;   // FFT length
constexpr double kSpacing = 0.25;        // m
constexpr double kLength = (kRecord - 1) * kSpacing;

IrregularityGeneration settings(std::uint64_t seed, double lambda_min = 1.0, double lambda_max = 120.0) {
  IrregularityGeneration g;
  g.seed = seed;
  g.spacing_m = kSpacing;
  g.length_m = kLength;
  g.wavelength_min_m = lambda_min;
  g.wavelength_max_m = lambda_max;
  return g;
}

TEST(TrackIrregularity, SameSeedSameSeriesOtherSeedOtherSeries) {
  const auto s = IrregularitySpectrum::fraClass(4);
  IrregularityGeneration g = settings(42);
  g.length_m = 500.0;
  const auto a = TrackIrregularity::generate(s, g), b = TrackIrregularity::generate(s, g);
  g.seed = 43;
  const auto c = TrackIrregularity::generate(s, g);
  for (const C comp : kAllIrregularityComponents) {
    EXPECT_EQ(a.series(comp), b.series(comp));
    double differ = 0.0;
    for (std::size_t i = 0; i < a.series(comp).size(); ++i)
      differ = std::max(differ, std::abs(a.series(comp)[i] - c.series(comp)[i]));
    EXPECT_GT(differ, 0.5 * std::sqrt(variance(a.series(comp))));
  }
  // switching a component off leaves the others as they were
  g.seed = 42;
  g.components = {true, false, true, false};
  const auto d = TrackIrregularity::generate(s, g);
  EXPECT_EQ(d.series(C::Vertical), a.series(C::Vertical));
  EXPECT_EQ(d.series(C::CrossLevel), a.series(C::CrossLevel));
  for (double v : d.series(C::Lateral)) EXPECT_EQ(v, 0.0);
}

TEST(TrackIrregularity, UniformDoublesFromEngineBits) {
  EXPECT_EQ(unitIntervalFromBits(0), 0.0);
  EXPECT_EQ(unitIntervalFromBits(~0ull), 1.0 - std::ldexp(1.0, -53));
  EXPECT_EQ(unitIntervalFromBits(1ull << 63), 0.5);
  // std::mt19937_64's 10000th output from the default seed is fixed by the C++ standard.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

struct SpectrumCase {
  const char* psd;
  C component;
};

TEST(TrackIrregularity, PeriodogramMatchesTheTargetInThirdOctaveBins) {
  const std::vector<SpectrumCase> cases = {{"fra_class_4", C::Vertical}, {"fra_class_4", C::CrossLevel},
                                           {"erri_low", C::Lateral}, {"erri_high", C::Gauge}};
  // band 2–120 m on a 0.5 m grid: an 8192 m record resolves the long wavelengths
  const int seeds = 8;
  const double spacing = 0.5;
  const double d_omega = kTwoPi / (kRecord * spacing);
  double worst = 0.0;
  for (const auto& sc : cases) {
    const auto spectrum = IrregularitySpectrum::byName(sc.psd);
    std::vector<double> mean(kRecord / 2 + 1, 0.0);
    for (int seed = 1; seed <= seeds; ++seed) {
      IrregularityGeneration g = settings(static_cast<std::uint64_t>(seed), 2.0, 120.0);
      g.spacing_m = spacing;
      g.length_m = (kRecord - 1) * spacing;
      g.components = {false, false, false, false};
      g.components[static_cast<std::size_t>(sc.component)] = true;
      const auto irr = TrackIrregularity::generate(spectrum, g);
      ASSERT_GE(irr.series(sc.component).size(), kRecord);
      const auto p = periodogram(irr.series(sc.component), kRecord, spacing);
      for (std::size_t j = 0; j < p.size(); ++j) mean[j] += p[j] / seeds;
    }
    // 1/3-octave bins centred on wavelengths 100 m … 2.5 m, all inside the 2–120 m band
    for (double lambda = 100.0; lambda >= 2.5; lambda /= std::pow(2.0, 1.0 / 3.0)) {
      const double centre = kTwoPi / lambda, lo = centre * std::pow(2.0, -1.0 / 6.0), hi = centre * std::pow(2.0, 1.0 / 6.0);
      const double ratio = bandPower(mean, d_omega, lo, hi) / targetPower(spectrum, sc.component, lo, hi);
      worst = std::max(worst, std::abs(ratio - 1.0));
      EXPECT_NEAR(ratio, 1.0, 0.20) << sc.psd << " " << irregularityComponentName(sc.component) << " λ = " << lambda;
    }
    // outside the band: 1/3-octave bins at 1.4 m and 200 m carry < 1 % of the target's power there
    for (const double lambda : {1.4, 200.0}) {
      const double centre = kTwoPi / lambda, lo = centre * std::pow(2.0, -1.0 / 6.0), hi = centre * std::pow(2.0, 1.0 / 6.0);
      EXPECT_LT(bandPower(mean, d_omega, lo, hi), 0.01 * targetPower(spectrum, sc.component, lo, hi))
          << sc.psd << " λ = " << lambda;
    }
  }
  std::printf("[ measured ] worst 1/3-octave band power deviation from the target: %.1f %%\n", 100.0 * worst);
}

TEST(TrackIrregularity, VarianceIsTheIntegralOfTheSpectrumOverTheBand) {
  const auto fra = IrregularitySpectrum::fraClass(4);
  for (const auto& band : {std::pair<double, double>{1.0, 120.0}, {3.0, 25.0}, {25.0, 70.0}}) {
    double mean_var = 0.0;
    const int seeds = 4;
    for (int seed = 1; seed <= seeds; ++seed) {
      IrregularityGeneration g = settings(static_cast<std::uint64_t>(100 + seed), band.first, band.second);
      g.components = {true, false, false, false};
      const auto irr = TrackIrregularity::generate(fra, g);
      mean_var += variance(irr.series(C::Vertical)) / seeds;
    }
    const double target = targetPower(fra, C::Vertical, kTwoPi / band.second, kTwoPi / band.first);
    std::printf("[ measured ] FRA class 4 vertical, %g–%g m: std %.3f mm, target %.3f mm\n", band.first, band.second,
                1000.0 * std::sqrt(mean_var), 1000.0 * std::sqrt(target));
    EXPECT_NEAR(mean_var / target, 1.0, 0.03) << band.first << "–" << band.second << " m";
    if (band.first == 3.0) {
      EXPECT_NEAR(1000.0 * std::sqrt(mean_var), 5.691, 0.06);  // scipy quad of the table
    }
  }
}

TEST(TrackIrregularity, CubicInterpolationIsExactForQuadraticsAndHasTheirSlope) {
  std::vector<double> s;
  std::array<std::vector<double>, kIrregularityComponentCount> cols;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.5 * i;
    s.push_back(x);
    cols[0].push_back(1e-3 * (0.3 + 0.2 * x - 0.05 * x * x));
    cols[1].push_back(2e-3 * x);
    cols[2].push_back(0.0);
    cols[3].push_back(-1e-3);
  }
  const auto t = TrackIrregularity::fromTable(s, cols);
  for (double x = 0.5; x <= 9.5; x += 0.0731) {  // interior intervals (central slopes)
    EXPECT_NEAR(t.value(C::Vertical, x), 1e-3 * (0.3 + 0.2 * x - 0.05 * x * x), 1e-15) << x;
    EXPECT_NEAR(t.slope(C::Vertical, x), 1e-3 * (0.2 - 0.1 * x), 1e-14) << x;
  }
  for (double x = 0.0; x <= 10.0; x += 0.37) EXPECT_NEAR(t.value(C::Lateral, x), 2e-3 * x, 1e-15);
  EXPECT_DOUBLE_EQ(t.value(C::Vertical, 10.0), cols[0].back());
  EXPECT_THROW(t.value(C::Vertical, -0.01), std::out_of_range);
  EXPECT_THROW(t.value(C::Vertical, 10.01), std::out_of_range);
}

TEST(TrackIrregularity, RailsFollowFromTheComponents) {
  IrregularityGeneration g = settings(7);
  g.length_m = 200.0;
  const auto irr = TrackIrregularity::generate(IrregularitySpectrum::fraClass(3), g);
  for (double x = 0.0; x <= 200.0; x += 3.3) {
    const auto c = irr.at(x);
    const auto r = irr.rails(x);
    EXPECT_NEAR(0.5 * (r.left_vertical_m + r.right_vertical_m), c.vertical_m, 1e-15);
    EXPECT_NEAR(r.right_vertical_m - r.left_vertical_m, c.cross_level_m, 1e-15);  // as a designed cant: right rail high
    EXPECT_NEAR(0.5 * (r.left_lateral_m + r.right_lateral_m), c.lateral_m, 1e-15);
    EXPECT_NEAR(r.left_lateral_m - r.right_lateral_m, c.gauge_m, 1e-15);  // wide: left rail further left
  }
}

TEST(TrackIrregularity, BadGenerationSettingsAreRejected) {
  const auto s = IrregularitySpectrum::fraClass(4);
  IrregularityGeneration g = settings(1);
  g.spacing_m = 0.3;  // 1 m < 4·0.3 m
  EXPECT_THROW(TrackIrregularity::generate(s, g), std::invalid_argument);
  g = settings(1, 10.0, 5.0);
  EXPECT_THROW(TrackIrregularity::generate(s, g), std::invalid_argument);
  g = settings(1);
  g.length_m = -1.0;
  EXPECT_THROW(TrackIrregularity::generate(s, g), std::invalid_argument);
}

// ---- the measured table ----

class IrregularityCsv : public ::testing::Test {
 protected:
  std::string path_ = ::testing::TempDir() + "irregularity_" + std::to_string(::getpid()) + ".csv";
  void TearDown() override { std::remove(path_.c_str()); }
  void write(const std::string& text) { std::ofstream(path_) << text; }
  std::string error(const std::string& text) {
    write(text);
    try {
      TrackIrregularity::readCsv(path_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  const std::string header_ = "chainage_m,vertical_m,lateral_m,cross_level_m,gauge_m\n";
};

TEST_F(IrregularityCsv, ReadsAGoodTable) {
  write("# measured 2026\n" + header_ + "0,0.001,0,0,0\n1, 0.002 ,0.001,-0.002,0.003\n\n2,0.003,0,0,0\n");
  const auto t = TrackIrregularity::readCsv(path_);
  ASSERT_EQ(t.chainage().size(), 3u);
  EXPECT_DOUBLE_EQ(t.value(C::Vertical, 1.0), 0.002);
  EXPECT_DOUBLE_EQ(t.value(C::Gauge, 1.0), 0.003);
  EXPECT_DOUBLE_EQ(t.rails(1.0).right_vertical_m, 0.002 - 0.001);  // cross-level −2 mm: the right rail low
}

TEST_F(IrregularityCsv, ErrorsNameFileLineColumnValueAndExpectation) {
  EXPECT_EQ(error("s,z\n0,0\n"), path_ + ":1: header 's,z': expected the columns "
                                         "'chainage_m,vertical_m,lateral_m,cross_level_m,gauge_m'");
  EXPECT_EQ(error(header_ + "0,0,0,0,0\n1,0,abc,0,0\n"),
            path_ + ":3: column 3 (lateral_m) = 'abc': is not a number; expected a deviation in metres");
  EXPECT_EQ(error(header_ + "0,0,0,0,0\n0,0,0,0,0\n"),
            path_ + ":3: column 1 (chainage_m) = '0': is not above the previous row's chainage 0 m; expected chainage "
                    "strictly increasing");
  EXPECT_EQ(error(header_ + "0,0,0,0\n"), path_ + ":2: row has 4 columns; expected 5 (" +
                                              "chainage_m,vertical_m,lateral_m,cross_level_m,gauge_m)");
  EXPECT_EQ(error(header_ + "0,0,0,0,0\n1,0,0,0,3.5\n"),
            path_ + ":3: column 5 (gauge_m) = '3.5': is beyond ±0.2 m; expected a deviation in metres (millimetres "
                    "divided by 1000)");
  EXPECT_EQ(error(header_ + "0,0,0,0,0\n"), path_ + ": has 1 data row(s); expected at least 2");
  EXPECT_EQ(error(""), path_ + ": is empty; expected the header 'chainage_m,vertical_m,lateral_m,cross_level_m,gauge_m' "
                               "and rows");
  EXPECT_EQ(error(header_ + "0,0,0,0,0\n1,0,0,nan,0\n"),
            path_ + ":3: column 4 (cross_level_m) = 'nan': is not a number; expected a deviation in metres");
  std::remove(path_.c_str());
  EXPECT_THROW(TrackIrregularity::readCsv(path_), ConfigError);
}

}  // namespace
}  // namespace locosim
