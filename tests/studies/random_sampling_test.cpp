// Tests of the random designs: the normal quantile against published values and against the
// cdf it inverts (erfc, an independent function), the moments of each distribution against
// their closed forms, the Latin hypercube's one-point-per-stratum property, and reproducibility
// by seed.
#include "studies/random_sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace locosim {
namespace {

TEST(RandomSampling, NormalQuantileMatchesPublishedValues) {
  // Abramowitz & Stegun Table 26.5 / standard tables.
  EXPECT_NEAR(standardNormalQuantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(standardNormalQuantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(standardNormalQuantile(0.025), -1.959963984540054, 1e-13);
  EXPECT_NEAR(standardNormalQuantile(0.8413447460685429), 1.0, 1e-12);
  EXPECT_NEAR(standardNormalQuantile(1e-10), -6.361340902404056, 1e-11);
  EXPECT_NEAR(standardNormalQuantile(1.0 - 1e-10), 6.361340902404056, 1e-5);  // 1 − 1e-10 is rounded in double
  EXPECT_THROW(standardNormalQuantile(0.0), std::invalid_argument);
  EXPECT_THROW(standardNormalQuantile(1.0), std::invalid_argument);
}

TEST(RandomSampling, NormalQuantileInvertsTheCdf) {
  for (double p : {1e-300, 1e-50, 1e-8, 0.001, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-9}) {
    const double x = standardNormalQuantile(p);
    const double back = p < 0.5 ? 0.5 * std::erfc(-x / std::sqrt(2.0)) : 1.0 - 0.5 * std::erfc(x / std::sqrt(2.0));
    EXPECT_NEAR(back / p, 1.0, p < 0.5 ? 1e-12 : 1e-9) << "p = " << p;
  }
}

TEST(RandomSampling, UnitStreamStaysInsideTheOpenIntervalAndIsUniform) {
  UnitUniformStream stream(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  std::vector<int> bins(10, 0);
  for (int i = 0; i < n; ++i) {
    const double u = stream.next();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    ++bins[static_cast<int>(u * 10)];
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
  double chi2 = 0.0;
  for (int b : bins) chi2 += (b - n / 10.0) * (b - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 27.9);  // χ²(9) at 0.999
  // below(n): every value, and nothing else, about equally often.
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[stream.below(7)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 450);
}

TEST(RandomSampling, DistributionsHaveTheirClosedFormMoments) {
  auto moments = [](const SampleDistribution& d, double& mean, double& var) {
    const UnitDesign design = monteCarloDesign(100000, 1, 11);
    double s = 0, s2 = 0;
    for (const auto& p : design) {
      const double x = d.quantile(p[0]);
      s += x;
      s2 += x * x;
    }
    mean = s / design.size();
    var = s2 / design.size() - mean * mean;
  };
  double mean, var;
  SampleDistribution uniform;
  uniform.kind = SampleDistribution::Kind::Uniform;
  uniform.low = -2.0;
  uniform.high = 4.0;
  moments(uniform, mean, var);
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(var, 36.0 / 12.0, 0.05);

  SampleDistribution normal;
  normal.kind = SampleDistribution::Kind::Normal;
  normal.mean = 45.0;
  normal.std = 0.3;
  normal.low = -INFINITY;
  normal.high = INFINITY;
  moments(normal, mean, var);
  EXPECT_NEAR(mean, 45.0, 4 * 0.3 / std::sqrt(1e5));
  EXPECT_NEAR(std::sqrt(var), 0.3, 0.005);

  // Truncated to [μ − σ, μ + 2σ]: mean μ + σ(φ(α) − φ(β))/Z, Z = Φ(β) − Φ(α).
  normal.mean = 0.0;
  normal.std = 1.0;
  normal.low = -1.0;
  normal.high = 2.0;
  moments(normal, mean, var);
  const double phi_a = std::exp(-0.5) / std::sqrt(2 * M_PI), phi_b = std::exp(-2.0) / std::sqrt(2 * M_PI);
  const double z = 0.5 * std::erfc(-2.0 / std::sqrt(2.0)) - 0.5 * std::erfc(1.0 / std::sqrt(2.0));
  EXPECT_NEAR(mean, (phi_a - phi_b) / z, 0.01);
  const UnitDesign design = monteCarloDesign(20000, 1, 3);
  for (const auto& p : design) {
    const double x = normal.quantile(p[0]);
    ASSERT_GE(x, -1.0);
    ASSERT_LE(x, 2.0);
  }

  SampleDistribution triangular;
  triangular.kind = SampleDistribution::Kind::Triangular;
  triangular.low = 0.0;
  triangular.mode = 1.0;
  triangular.high = 4.0;
  moments(triangular, mean, var);
  EXPECT_NEAR(mean, 5.0 / 3.0, 0.02);
  EXPECT_NEAR(var, (0 + 1 + 16 - 0 - 0 - 4) / 18.0, 0.03);  // (a²+b²+c²−ab−ac−bc)/18
}

TEST(RandomSampling, LatinHypercubeHasOnePointInEveryStratumOfEveryDimension) {
  const std::size_t n = 50, d = 7;
  const UnitDesign design = latinHypercubeDesign(n, d, 20261218);
  ASSERT_EQ(design.size(), n);
  for (std::size_t k = 0; k < d; ++k) {
    std::set<std::size_t> strata;
    for (const auto& point : design) {
      ASSERT_GT(point[k], 0.0);
      ASSERT_LT(point[k], 1.0);
      strata.insert(static_cast<std::size_t>(point[k] * n));
    }
    EXPECT_EQ(strata.size(), n) << "dimension " << k;
  }
  // A Monte Carlo design of the same size almost surely leaves strata empty.
  const UnitDesign random = monteCarloDesign(n, 1, 20261218);
  std::set<std::size_t> strata;
  for (const auto& point : random) strata.insert(static_cast<std::size_t>(point[0] * n));
  EXPECT_LT(strata.size(), n);
}

TEST(RandomSampling, DesignsAreReproducibleBySeed) {
  EXPECT_EQ(latinHypercubeDesign(20, 3, 5), latinHypercubeDesign(20, 3, 5));
  EXPECT_EQ(monteCarloDesign(20, 3, 5), monteCarloDesign(20, 3, 5));
  EXPECT_NE(latinHypercubeDesign(20, 3, 5), latinHypercubeDesign(20, 3, 6));
  // The generator is std::mt19937_64, whose 10000th output the standard fixes.
  std::mt19937_64 engine(5489u);
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

}  // namespace
}  // namespace locosim
