// Welford statistics against two-pass formulas, Chan merge, and restart arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/running_stats.h"

using friction::RunningCovariance;
using friction::RunningStats;

namespace {
struct TwoPass {
  double mean_x = 0, mean_y = 0, var_x = 0, var_y = 0, cov = 0, corr = 0;
};

TwoPass two_pass(const std::vector<double>& x, const std::vector<double>& y) {
  TwoPass t;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    t.mean_x += x[i];
    t.mean_y += y[i];
  }
  t.mean_x /= n;
  t.mean_y /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - t.mean_x) * (x[i] - t.mean_x);
    syy += (y[i] - t.mean_y) * (y[i] - t.mean_y);
    sxy += (x[i] - t.mean_x) * (y[i] - t.mean_y);
  }
  t.var_x = sxx / (n - 1);
  t.var_y = syy / (n - 1);
  t.cov = sxy / (n - 1);
  t.corr = sxy / std::sqrt(sxx * syy);
  return t;
}

// Correlated series with a large offset (a naive sum-of-squares would lose digits).
void series(int n, unsigned seed, std::vector<double>* x, std::vector<double>* y) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double a = g(gen), b = g(gen);
    x->push_back(1e6 + 3.0 * a);
    y->push_back(-2e5 + 0.5 * a + 2.0 * b);
  }
}
}  // namespace

TEST(RunningStats, MatchesTwoPassOnRandomData) {
  std::vector<double> x, y;
  series(5000, 42, &x, &y);
  RunningStats sx;
  RunningCovariance c;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx.add(x[i]);
    c.add(x[i], y[i]);
  }
  const TwoPass t = two_pass(x, y);
  EXPECT_EQ(sx.count(), 5000.0);
  EXPECT_NEAR(sx.mean(), t.mean_x, 1e-12 * std::fabs(t.mean_x));
  EXPECT_NEAR(sx.variance(), t.var_x, 1e-8 * t.var_x);
  EXPECT_NEAR(sx.stddev(), std::sqrt(t.var_x), 1e-8 * std::sqrt(t.var_x));
  EXPECT_NEAR(sx.population_variance(), t.var_x * 4999.0 / 5000.0, 1e-8 * t.var_x);
  EXPECT_NEAR(c.mean_x(), t.mean_x, 1e-12 * std::fabs(t.mean_x));
  EXPECT_NEAR(c.mean_y(), t.mean_y, 1e-12 * std::fabs(t.mean_y));
  EXPECT_NEAR(c.variance_x(), t.var_x, 1e-8 * t.var_x);
  EXPECT_NEAR(c.variance_y(), t.var_y, 1e-8 * t.var_y);
  EXPECT_NEAR(c.covariance(), t.cov, 1e-8 * std::fabs(t.cov));
  EXPECT_NEAR(c.correlation(), t.corr, 1e-9);
  // Population value of the construction: 1.5 / (3 sqrt(4.25)) = 0.2425.
  EXPECT_NEAR(c.correlation(), 1.5 / (3.0 * std::sqrt(4.25)), 0.05);
}

TEST(RunningStats, MergeEqualsSinglePass) {
  std::vector<double> x, y;
  series(1001, 7, &x, &y);
  for (std::size_t split : {std::size_t(0), std::size_t(1), std::size_t(400), x.size()}) {
    RunningStats a, b, all;
    RunningCovariance ca, cb, call;
    for (std::size_t i = 0; i < x.size(); ++i) {
      (i < split ? a : b).add(x[i]);
      (i < split ? ca : cb).add(x[i], y[i]);
      all.add(x[i]);
      call.add(x[i], y[i]);
    }
    a.merge(b);
    ca.merge(cb);
    EXPECT_EQ(a.count(), all.count());
    EXPECT_NEAR(a.mean(), all.mean(), 1e-12 * std::fabs(all.mean())) << split;
    EXPECT_NEAR(a.variance(), all.variance(), 1e-9 * all.variance()) << split;
    EXPECT_EQ(ca.count(), call.count());
    EXPECT_NEAR(ca.mean_y(), call.mean_y(), 1e-12 * std::fabs(call.mean_y()));
    EXPECT_NEAR(ca.covariance(), call.covariance(), 1e-9 * std::fabs(call.covariance()));
    EXPECT_NEAR(ca.variance_y(), call.variance_y(), 1e-9 * call.variance_y());
    EXPECT_NEAR(ca.correlation(), call.correlation(), 1e-10);
  }
}

TEST(RunningStats, ConstantSeriesHasZeroSpreadAndZeroCorrelation) {
  RunningStats s;
  RunningCovariance c;
  for (int i = 0; i < 100; ++i) {
    s.add(0.1);
    c.add(0.1, i);
  }
  EXPECT_DOUBLE_EQ(s.mean(), 0.1);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.stddev(), 0.0);
  EXPECT_EQ(c.covariance(), 0.0);
  EXPECT_EQ(c.correlation(), 0.0);  // defined as 0, not 0/0
}

TEST(RunningStats, EmptyAndSingleSampleAreFinite) {
  RunningStats s;
  RunningCovariance c;
  EXPECT_EQ(s.count(), 0.0);
  EXPECT_EQ(s.mean(), 0.0);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.population_variance(), 0.0);
  EXPECT_EQ(s.stddev(), 0.0);
  EXPECT_EQ(c.covariance(), 0.0);
  EXPECT_EQ(c.correlation(), 0.0);
  s.add(-3.5);
  c.add(2.0, 5.0);
  EXPECT_EQ(s.count(), 1.0);
  EXPECT_EQ(s.mean(), -3.5);
  EXPECT_EQ(s.variance(), 0.0);
  EXPECT_EQ(s.stddev(), 0.0);
  EXPECT_EQ(c.mean_x(), 2.0);
  EXPECT_EQ(c.mean_y(), 5.0);
  EXPECT_EQ(c.variance_x(), 0.0);
  EXPECT_EQ(c.covariance(), 0.0);
  EXPECT_EQ(c.correlation(), 0.0);
  // Two samples: variance with n-1: (1 - 2)^2 * 2 / 1 / 4 = 0.5.
  s.reset();
  s.add(1.0);
  s.add(2.0);
  EXPECT_DOUBLE_EQ(s.variance(), 0.5);
  c.add(4.0, 1.0);  // (2,5), (4,1): perfectly anticorrelated
  EXPECT_DOUBLE_EQ(c.correlation(), -1.0);
  EXPECT_DOUBLE_EQ(c.covariance(), -4.0);  // (-1)(2) + (1)(-2), / 1
}

TEST(RunningStats, ArrayRoundTripAndValidation) {
  RunningStats s;
  RunningCovariance c;
  for (int i = 0; i < 10; ++i) {
    s.add(i * 0.5);
    c.add(i, i * i);
  }
  double a[RunningStats::kArraySize], b[RunningCovariance::kArraySize];
  s.to_array(a);
  c.to_array(b);
  RunningStats s2;
  RunningCovariance c2;
  ASSERT_TRUE(RunningStats::from_array(a, &s2));
  ASSERT_TRUE(RunningCovariance::from_array(b, &c2));
  EXPECT_EQ(s2.count(), s.count());
  EXPECT_EQ(s2.mean(), s.mean());
  EXPECT_EQ(s2.variance(), s.variance());
  EXPECT_EQ(c2.covariance(), c.covariance());
  EXPECT_EQ(c2.correlation(), c.correlation());
  // Continuing after a restore is the same as never stopping.
  s.add(7.0);
  s2.add(7.0);
  EXPECT_EQ(s2.variance(), s.variance());

  const double bad_n[3] = {2.5, 1.0, 1.0}, neg_m2[3] = {3.0, 1.0, -1.0},
               nan_mean[3] = {3.0, NAN, 1.0}, empty_mean[3] = {0.0, 1.0, 0.0};
  for (const double* bad : {bad_n, neg_m2, nan_mean, empty_mean}) {
    RunningStats t = s;
    EXPECT_FALSE(RunningStats::from_array(bad, &t));
    EXPECT_EQ(t.count(), s.count());  // untouched
  }
  const double bad_c[6] = {-1.0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(RunningCovariance::from_array(bad_c, &c2));
  const double empty_c[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(RunningCovariance::from_array(empty_c, &c2));
  EXPECT_EQ(c2.count(), 0.0);
}
