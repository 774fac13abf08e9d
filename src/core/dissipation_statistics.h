// The running statistics of compute dissipation, engine-independent: one
// RunningStats per per-sample column, the series the ratio-of-means extras
// need, the Eq. 3 covariances, the layer's wall offsets and the profile; the
// global vector (dissipation_columns.def) formed from them; and their flat
// form for restart files (a compute of the same ID continues them).
#pragma once

#include <string>
#include <vector>

#include "columns.h"
#include "dissipation_profile.h"
#include "dissipation_sample.h"
#include "running_stats.h"

namespace friction {

class DissipationStatistics {
 public:
  explicit DissipationStatistics(int profile_bins = 0);

  void add(const SampleValues& v, bool detached);
  double samples() const { return samples_; }
  const double* last() const { return last_; }  // columns of the last sample (0 before any)

  // The kVectorSize values of the vector; kTimeShare is left 0 (the adapter's).
  // Before the first sample every value but `samples` is NaN: no number is
  // reported that no sample measured.
  void vector(double* out) const;

  LayerMemory memory;         // carried between samples
  ProfileAccumulator profile;
  // What the statistics are of (the adapter's words, e.g. "group flow, wall walls"):
  // stored in restart data, and a restart of other statistics is refused.
  std::string label;

  // Restart data: a header {layout version, kNumSample, kNumExtra, profile bins,
  // label length, keys length, label characters, the per-sample keys} and the
  // statistics, restored by key (a file without a key this version has, or
  // with one it does not know, is refused by name). Version 3 files (layout
  // 1, no keys) are read as layout 1. from_array() returns "" on success,
  // else why not; it checks every count against `n` before reading.
  std::vector<double> to_array() const;
  std::string from_array(const double* in, int n);

 private:
  RunningStats stats_[diss::kNumSample];
  RunningStats gdot_v_;    // |gammadot| V per sample
  RunningStats work_;      // all contact work per sample
  RunningStats detached_;  // 1 for a sample with a wall out of contact
  RunningCovariance corr_lhs_;  // gammadot and the contact shear stress (Eq. 3 left side)
  RunningCovariance corr_rhs_;  // N_c and <Gamma_c> (Eq. 3 right side)
  double last_[diss::kNumSample] = {};
  double samples_ = 0.0;  // samples taken (a quantity's own count may be lower: NaN samples are left out)
};

}  // namespace friction
