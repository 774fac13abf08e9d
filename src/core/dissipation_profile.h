// The profile across the layer of compute dissipation (keyword `profile N`),
// engine-independent: per-bin sums of one sample -> running means -> the
// columns of profile_columns.def.
//
// Per sample the adapter fills, for each of the N bins of a BinGrid over the
// layer, kFields raw sums (reduced over ranks) in the order of RawField:
// grains by the bin of their centre; contacts by the fraction of their branch
// vector in each bin (contact_bin_weights: the true fraction for the stress,
// the fraction normalised over the layer for counts and dissipation).
#pragma once

#include <vector>

#include "dissipation_sample.h"
#include "kinetic_stress.h"
#include "layer_geometry.h"

namespace friction {

enum RawField : int {
  kRawGrains = 0,     // grains (centres in the bin)
  kRawSolidVolume,    // their volume
  kRawMomentum,       // their MomentumSums, MomentumSums::kSize values from here
  kRawLfYY = kRawMomentum + MomentumSums::kSize,  // sum w l_y f_y (true fraction)
  kRawLfYX,           // sum w l_y f_x (true fraction)
  kRawContacts,       // sum of the normalised weights
  kRawGammaN,         // Gamma_n, normalised weights
  kRawGammaS,         // -F_t.v_t of sliding contacts
  kRawGammaT,         // tangential damping power
  kRawStick,          // sticking-spring work rate
  kNumRawFields
};

// Calls f(bin, true_fraction, normalised_fraction) for the bins that the
// branch vector from y_i to y_j crosses. A branch vector wholly outside the
// grid counts, normalised, in the nearest end bin (true fraction 0).
template <class F>
void contact_bin_weights(const BinGrid& g, double y_i, double y_j, F&& f) {
  double inside = 0.0;
  for_each_bin_fraction(g, y_i, y_j, [&](int, double w) { inside += w; });
  if (inside > 0.0) {
    for_each_bin_fraction(g, y_i, y_j, [&](int b, double w) { f(b, w, w / inside); });
  } else {
    f(g.index(0.5 * (y_i + y_j)), 0.0, 1.0);
  }
}

class ProfileAccumulator {
 public:
  explicit ProfileAccumulator(int bins = 0);
  int bins() const { return n_; }
  double samples() const { return samples_; }
  // raw[b * kNumRawFields + field]; g: the sample's geometry (bins over g.layer)
  void add_sample(const double* raw, const SampleGeometry& g);
  // out[b][k]: bin b's column cols[k] (profile_columns.def; cols empty: every
  // column in order) from the running means; NaN where undefined (no grains
  // in a bin: no velocity, Z, temperature) and before any sample
  void columns(double** out, const std::vector<int>& cols = {}) const;
  std::vector<double> to_array() const;
  bool from_array(const double* in, int n);  // false if the size or the bin count differs

 private:
  void bin_columns(int b, double* out) const;  // every column of bin b
  enum Mean : int { mGrains = 0, mSolid, mMass, mPx, mKinYY, mKinYX, mKinTrace, mLfYY, mLfYX, mContacts,
                    mGammaN, mGammaS, mGammaT, mStick, mVolume, kNumMeans };
  int n_ = 0;
  double samples_ = 0.0;
  double height_sum_ = 0.0;
  std::vector<double> sums_;  // n_ x kNumMeans
};

}  // namespace friction
