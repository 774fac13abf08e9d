#include "running_stats.h"

#include <algorithm>
#include <cmath>

namespace friction {

namespace {
bool valid_count(double n) { return std::isfinite(n) && n >= 0.0 && n == std::floor(n); }
bool all_finite(const double* a, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}
}  // namespace

void RunningStats::add(double x) {
  n_ += 1.0;
  const double d = x - mean_;
  mean_ += d / n_;
  m2_ += d * (x - mean_);
}

void RunningStats::merge(const RunningStats& o) {
  if (o.n_ == 0.0) return;
  if (n_ == 0.0) {
    *this = o;
    return;
  }
  const double n = n_ + o.n_;
  const double d = o.mean_ - mean_;
  mean_ += d * (o.n_ / n);
  m2_ += o.m2_ + d * d * (n_ * o.n_ / n);
  n_ = n;
}

double RunningStats::variance() const { return n_ > 1.0 ? m2_ / (n_ - 1.0) : 0.0; }
double RunningStats::population_variance() const { return n_ > 0.0 ? m2_ / n_ : 0.0; }
double RunningStats::stddev() const { return std::sqrt(variance()); }

void RunningStats::to_array(double* out) const {
  out[0] = n_;
  out[1] = mean_;
  out[2] = m2_;
}

bool RunningStats::from_array(const double* in, RunningStats* out) {
  if (!all_finite(in, kArraySize) || !valid_count(in[0]) || in[2] < 0.0) return false;
  if (in[0] == 0.0 && (in[1] != 0.0 || in[2] != 0.0)) return false;
  out->n_ = in[0];
  out->mean_ = in[1];
  out->m2_ = in[2];
  return true;
}

void RunningCovariance::add(double x, double y) {
  n_ += 1.0;
  const double dx = x - mean_x_;
  mean_x_ += dx / n_;
  const double dy = y - mean_y_;
  mean_y_ += dy / n_;
  m2x_ += dx * (x - mean_x_);
  m2y_ += dy * (y - mean_y_);
  cxy_ += dx * (y - mean_y_);
}

void RunningCovariance::merge(const RunningCovariance& o) {
  if (o.n_ == 0.0) return;
  if (n_ == 0.0) {
    *this = o;
    return;
  }
  const double n = n_ + o.n_;
  const double w = n_ * o.n_ / n;
  const double dx = o.mean_x_ - mean_x_;
  const double dy = o.mean_y_ - mean_y_;
  mean_x_ += dx * (o.n_ / n);
  mean_y_ += dy * (o.n_ / n);
  m2x_ += o.m2x_ + dx * dx * w;
  m2y_ += o.m2y_ + dy * dy * w;
  cxy_ += o.cxy_ + dx * dy * w;
  n_ = n;
}

double RunningCovariance::variance_x() const { return n_ > 1.0 ? m2x_ / (n_ - 1.0) : 0.0; }
double RunningCovariance::variance_y() const { return n_ > 1.0 ? m2y_ / (n_ - 1.0) : 0.0; }
double RunningCovariance::covariance() const { return n_ > 1.0 ? cxy_ / (n_ - 1.0) : 0.0; }

double RunningCovariance::correlation() const {
  if (!(m2x_ > 0.0 && m2y_ > 0.0)) return 0.0;
  const double r = cxy_ / std::sqrt(m2x_ * m2y_);
  return std::max(-1.0, std::min(1.0, r));  // clamp round-off
}

void RunningCovariance::to_array(double* out) const {
  out[0] = n_;
  out[1] = mean_x_;
  out[2] = mean_y_;
  out[3] = m2x_;
  out[4] = m2y_;
  out[5] = cxy_;
}

bool RunningCovariance::from_array(const double* in, RunningCovariance* out) {
  if (!all_finite(in, kArraySize) || !valid_count(in[0]) || in[3] < 0.0 || in[4] < 0.0)
    return false;
  if (in[0] == 0.0 && (in[1] != 0.0 || in[2] != 0.0 || in[3] != 0.0 || in[4] != 0.0 || in[5] != 0.0))
    return false;
  out->n_ = in[0];
  out->mean_x_ = in[1];
  out->mean_y_ = in[2];
  out->m2x_ = in[3];
  out->m2y_ = in[4];
  out->cxy_ = in[5];
  return true;
}

}  // namespace friction
