// Running statistics of time series, for the paper's "error bars are standard
// deviations in time": Welford's one-pass mean and variance, a two-series
// covariance and correlation coefficient, Chan et al.'s pairwise merge (to
// combine MPI ranks or restarted runs), and a flat array of doubles for restart
// files.
//
// Conventions when there is too little data (never NaN):
//   n = 0: mean 0, variance 0, std dev 0, covariance 0, correlation 0.
//   n = 1: mean = the sample, variance (n-1 denominator) 0, covariance 0.
//   correlation = 0 when either series has zero spread (e.g. constant).
// Counts are stored as doubles (exact up to 2^53 samples).
#pragma once

#include <cstddef>

namespace friction {

class RunningStats {
 public:
  static constexpr std::size_t kArraySize = 3;  // {n, mean, M2}

  void add(double x);
  void merge(const RunningStats& other);  // as if other's samples were added
  void reset() { *this = RunningStats(); }

  double count() const { return n_; }
  double mean() const { return mean_; }
  double variance() const;             // sample variance, M2 / (n - 1)
  double population_variance() const;  // M2 / n
  double stddev() const;               // sqrt(variance())
  double sum_sq_dev() const { return m2_; }  // M2 = sum (x - mean)^2

  void to_array(double* out) const;  // kArraySize doubles
  // False (and *out untouched) unless n is a non-negative integer, M2 >= 0,
  // all finite, and n = 0 implies mean = M2 = 0.
  static bool from_array(const double* in, RunningStats* out);

 private:
  double n_ = 0.0;
  double mean_ = 0.0;
  double m2_ = 0.0;
};

class RunningCovariance {
 public:
  static constexpr std::size_t kArraySize = 6;  // {n, mean_x, mean_y, M2x, M2y, Cxy}

  void add(double x, double y);
  void merge(const RunningCovariance& other);
  void reset() { *this = RunningCovariance(); }

  double count() const { return n_; }
  double mean_x() const { return mean_x_; }
  double mean_y() const { return mean_y_; }
  double variance_x() const;   // sample variances, (n - 1) denominator
  double variance_y() const;
  double covariance() const;   // sample covariance, Cxy / (n - 1)
  double correlation() const;  // Cxy / sqrt(M2x M2y), in [-1, 1]

  void to_array(double* out) const;
  static bool from_array(const double* in, RunningCovariance* out);

 private:
  double n_ = 0.0;
  double mean_x_ = 0.0, mean_y_ = 0.0;
  double m2x_ = 0.0, m2y_ = 0.0, cxy_ = 0.0;
};

}  // namespace friction
