#include "dissipation_profile.h"

#include <cmath>

#include "columns.h"

namespace friction {

ProfileAccumulator::ProfileAccumulator(int bins) : n_(bins > 0 ? bins : 0), sums_(n_ * kNumMeans, 0.0) {}

void ProfileAccumulator::add_sample(const double* raw, const SampleGeometry& g) {
  if (n_ == 0) return;
  const double sgn = g.shear_rate < 0.0 ? -1.0 : 1.0;  // flow sense, as shear_in_flow_sense()
  const double bin_volume = g.area * g.layer.length() / n_;
  for (int b = 0; b < n_; ++b) {
    const double* r = raw + b * kNumRawFields;
    double* s = &sums_[b * kNumMeans];
    const MomentumSums mom = MomentumSums::from_array(r + kRawMomentum);
    double fl[kNumSym];
    fluctuation_sums(mom, mom, fl);
    s[mGrains] += r[kRawGrains];
    s[mSolid] += r[kRawSolidVolume];
    s[mMass] += mom.m;
    s[mPx] += mom.p[0];
    s[mKinYY] += fl[kYY];
    s[mKinYX] += -fl[kXY] * sgn;
    s[mKinTrace] += fl[kXX] + fl[kYY] + fl[kZZ];
    s[mLfYY] += r[kRawLfYY];
    s[mLfYX] += -r[kRawLfYX] * sgn;
    s[mContacts] += r[kRawContacts];
    s[mGammaN] += r[kRawGammaN];
    s[mGammaS] += r[kRawGammaS];
    s[mGammaT] += r[kRawGammaT];
    s[mStick] += r[kRawStick];
    s[mVolume] += bin_volume;
  }
  samples_ += 1.0;
  height_sum_ += g.layer.length();
}

void ProfileAccumulator::columns(double** out, const std::vector<int>& cols) const {
  using namespace profile;
  const int ncols = cols.empty() ? kNumColumns : static_cast<int>(cols.size());
  double row[kNumColumns];
  for (int b = 0; b < n_; ++b) {
    bin_columns(b, row);
    for (int k = 0; k < ncols; ++k) out[b][k] = row[cols.empty() ? k : cols[k]];
  }
}

void ProfileAccumulator::bin_columns(int b, double* o) const {
  using namespace profile;
  const double nan = std::nan("");
  for (int k = 0; k < kNumColumns; ++k) o[k] = nan;
  o[kY] = (b + 0.5) / n_;
  if (!(samples_ > 0.0)) return;  // no sample yet: nothing measured
  auto mean = [&](int bin, int m) { return sums_[bin * kNumMeans + m] / samples_; };
  auto ratio = [nan](double a, double c) { return c > 0.0 ? a / c : nan; };
  auto vx = [&](int bin) { return ratio(mean(bin, mPx), mean(bin, mMass)); };
  const double dy = height_sum_ / samples_ / n_;
  const double v = mean(b, mVolume);
  o[kGrains] = mean(b, mGrains);
  o[kPhi] = ratio(mean(b, mSolid), v);
  o[kVx] = vx(b);
  if (n_ > 1 && dy > 0.0) {
    const int lo = b > 0 ? b - 1 : 0, hi = b < n_ - 1 ? b + 1 : n_ - 1;
    o[kShearRate] = (vx(hi) - vx(lo)) / ((hi - lo) * dy);
  }
  o[kTemperature] = ratio(mean(b, mKinTrace), 3.0 * mean(b, mMass));
  o[kSigmaYYContact] = ratio(mean(b, mLfYY), v);
  o[kSigmaYXContact] = ratio(mean(b, mLfYX), v);
  o[kSigmaYYKin] = ratio(mean(b, mKinYY), v);
  o[kSigmaYXKin] = ratio(mean(b, mKinYX), v);
  o[kSigmaYYTotal] = o[kSigmaYYContact] + o[kSigmaYYKin];
  o[kSigmaYXTotal] = o[kSigmaYXContact] + o[kSigmaYXKin];
  o[kMuTotal] = ratio(o[kSigmaYXTotal], o[kSigmaYYTotal]);
  o[kZ] = ratio(2.0 * mean(b, mContacts), mean(b, mGrains));
  o[kDissN] = ratio(mean(b, mGammaN), v);
  o[kDissS] = ratio(mean(b, mGammaS), v);
  o[kDissT] = ratio(mean(b, mGammaT), v);
  o[kStick] = ratio(mean(b, mStick), v);
  o[kWork] = o[kDissN] + o[kDissS] + o[kDissT] + o[kStick];
  o[kMu6Local] = ratio(o[kWork], o[kSigmaYYTotal] * std::fabs(o[kShearRate]));
}

std::vector<double> ProfileAccumulator::to_array() const {
  std::vector<double> out = {static_cast<double>(n_), samples_, height_sum_};
  out.insert(out.end(), sums_.begin(), sums_.end());
  return out;
}

bool ProfileAccumulator::from_array(const double* in, int n) {
  if (n < 3 || in[0] != n_ || n != 3 + n_ * kNumMeans) return false;
  if (!(in[1] >= 0.0) || !std::isfinite(in[2])) return false;
  samples_ = in[1];
  height_sum_ = in[2];
  sums_.assign(in + 3, in + n);
  return true;
}

}  // namespace friction
