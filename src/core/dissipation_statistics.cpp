#include "dissipation_statistics.h"

#include <cmath>
#include <string>

namespace friction {

namespace {
constexpr double kLayoutVersion = 3;  // 3: the header with the label; columns of dissipation_columns.def
constexpr int kHeader = 5;  // + the label's characters
}  // namespace

DissipationStatistics::DissipationStatistics(int profile_bins) : profile(profile_bins) {}

void DissipationStatistics::add(const SampleValues& v, bool detached) {
  using namespace diss;
  for (int k = 0; k < kNumSample; ++k) {
    stats_[k].add(v.column[k]);
    last_[k] = v.column[k];
  }
  gdot_v_.add(v.gdot_v);
  work_.add(v.contact_work);
  detached_.add(detached ? 1.0 : 0.0);
  corr_lhs_.add(v.column[kGammadot], v.column[kSigmaYX]);
  const double nc = v.column[kNc];
  corr_rhs_.add(nc, nc > 0 ? v.quantities.total_dissipation / nc : 0.0);
}

void DissipationStatistics::vector(double* out) const {
  using namespace diss;
  if (samples() == 0) {
    for (int k = 0; k < kVectorSize; ++k) out[k] = std::nan("");
    out[2 * kNumSample + kSamples] = 0.0;
    out[2 * kNumSample + kTimeShare] = 0.0;
    return;
  }
  for (int k = 0; k < kNumSample; ++k) {
    out[k] = stats_[k].mean();
    out[kNumSample + k] = stats_[k].stddev();
  }
  double* extra = out + 2 * kNumSample;
  auto rel_cov = [](const RunningCovariance& c) {
    const double m = c.mean_x() * c.mean_y();
    return m != 0.0 ? c.covariance() / m : 0.0;
  };
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  extra[kCorrLhs] = rel_cov(corr_lhs_);
  extra[kCorrRhs] = rel_cov(corr_rhs_);
  extra[kSamples] = stats_[0].count();
  extra[kTimeShare] = 0.0;
  const double syy = stats_[kSigmaYY].mean(), syx = stats_[kSigmaYX].mean();
  extra[kMu7OfMeans] = ratio(syx, syy);
  extra[kMu6OfMeans] = ratio(work_.mean(), syy * gdot_v_.mean());
  extra[kLastKinetic] = last_[kKinetic];
  extra[kLastElastic] = last_[kElastic];
  extra[kLastWgElastic] = last_[kWgElastic];
  extra[kDetached] = detached_.mean();
  const double tyy = stats_[kSigmaYYTotal].mean();
  extra[kMuTotalOfMeans] = ratio(stats_[kSigmaYXTotal].mean(), tyy);
  extra[kMu6TotalOfMeans] = ratio(work_.mean(), tyy * gdot_v_.mean());
  extra[kMu7LayerOfMeans] = ratio(stats_[kSigmaYXLayer].mean(), stats_[kSigmaYYLayer].mean());
}

std::vector<double> DissipationStatistics::to_array() const {
  std::vector<double> out = {kLayoutVersion, static_cast<double>(diss::kNumSample),
                             static_cast<double>(diss::kNumExtra), static_cast<double>(profile.bins()),
                             static_cast<double>(label.size())};
  for (char c : label) out.push_back(static_cast<unsigned char>(c));
  double buf[RunningCovariance::kArraySize];
  auto put = [&](const double* p, std::size_t n) { out.insert(out.end(), p, p + n); };
  for (const RunningStats& st : stats_) {
    st.to_array(buf);
    put(buf, RunningStats::kArraySize);
  }
  for (const RunningStats* st : {&gdot_v_, &work_, &detached_}) {
    st->to_array(buf);
    put(buf, RunningStats::kArraySize);
  }
  for (const RunningCovariance* c : {&corr_lhs_, &corr_rhs_}) {
    c->to_array(buf);
    put(buf, RunningCovariance::kArraySize);
  }
  put(last_, diss::kNumSample);
  out.push_back(memory.top_offset);
  out.push_back(memory.bottom_offset);
  const std::vector<double> prof = profile.to_array();
  out.insert(out.end(), prof.begin(), prof.end());
  return out;
}

std::string DissipationStatistics::from_array(const double* in, int n) {
  using namespace diss;
  if (n < kHeader || in[0] != kLayoutVersion || in[1] != kNumSample || in[2] != kNumExtra)
    return "they were written by another version of compute dissipation (other columns)";
  const int nlabel = n > kHeader - 1 ? static_cast<int>(in[4]) : -1;
  if (nlabel < 0 || nlabel > 4096 || n < kHeader + nlabel) return "they are truncated";
  std::string stored;
  for (int k = 0; k < nlabel; ++k) stored.push_back(static_cast<char>(static_cast<int>(in[kHeader + k])));
  if (stored != label)
    return "they are the statistics of a compute on " + stored + ", this one is on " + label;
  if (in[3] != profile.bins())
    return "they hold a profile of " + std::to_string(static_cast<long>(in[3])) + " bins, this compute has " +
           std::to_string(profile.bins()) + " (keyword 'profile')";
  constexpr int ks = RunningStats::kArraySize, kc = RunningCovariance::kArraySize;
  const int head = kHeader + nlabel;
  const int fixed = head + (kNumSample + 3) * ks + 2 * kc + kNumSample + 2;
  if (n < fixed) return "they are truncated";
  DissipationStatistics next(profile.bins());
  next.label = label;
  const double* p = in + head;
  for (RunningStats& st : next.stats_) {
    if (!RunningStats::from_array(p, &st)) return "they are corrupt";
    p += ks;
  }
  for (RunningStats* st : {&next.gdot_v_, &next.work_, &next.detached_}) {
    if (!RunningStats::from_array(p, st)) return "they are corrupt";
    p += ks;
  }
  for (RunningCovariance* c : {&next.corr_lhs_, &next.corr_rhs_}) {
    if (!RunningCovariance::from_array(p, c)) return "they are corrupt";
    p += kc;
  }
  for (int k = 0; k < kNumSample; ++k) next.last_[k] = *p++;
  next.memory.top_offset = *p++;
  next.memory.bottom_offset = *p++;
  if (!next.profile.from_array(p, n - fixed)) return "their profile part is corrupt";
  *this = next;
  return "";
}

}  // namespace friction
