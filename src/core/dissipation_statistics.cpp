#include "dissipation_statistics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "output_layout.h"

namespace friction {

namespace {
// 3: header {3, kNumSample, kNumExtra, bins, label length} + the label: the
//    statistics in .def order, which was layout 1's (53 per-sample quantities).
// 4: header {4, kNumSample, kNumExtra, bins, label length, names length} +
//    the label + the per-sample keys, space-separated: the statistics in that
//    order, restored by name.
constexpr double kLayoutVersion = 4;
constexpr int kHeader = 6;  // + the label's and the names' characters
constexpr int kHeaderV3 = 5;

void put_text(std::vector<double>& out, const std::string& text) {
  for (char c : text) out.push_back(static_cast<unsigned char>(c));
}
bool get_text(const double* in, int n, std::string* out) {
  out->clear();
  for (int k = 0; k < n; ++k) {
    const double c = in[k];
    if (!(c >= 0.0 && c < 256.0) || c != std::floor(c)) return false;
    out->push_back(static_cast<char>(static_cast<int>(c)));
  }
  return true;
}
// A count stored as a double: a whole number in [0, limit], else -1.
int count_of(double x, int limit) {
  return (x >= 0.0 && x <= limit && x == std::floor(x)) ? static_cast<int>(x) : -1;
}
// Keys appended after a restart file was written, whose value was 0 in every
// sample an earlier version could take (it refused the scenes where they are
// not 0: rolling resistance and cohesion before 2026-12-22), each with a key of the file
// that was defined (not NaN) in the same samples. A file without such a key
// restores it as 0 in that many samples; any other missing key is refused.
const char* zero_before_added(const std::string& key) {
  static const std::pair<const char*, const char*> added[] = {
      {"mu_r", "mu_n"},          {"gr_sum", "gn_sum"},       {"roll_spring_power", "gn_sum"},
      {"rolling_limit_fraction", "sliding_fraction"}, {"roll_elastic", "elastic"},
      {"wg_gr_sum", "wg_gn_sum"}, {"wg_roll_spring_power", "wg_gn_sum"},
      {"cohesive_energy", "elastic"}, {"wg_cohesive_energy", "wg_elastic"},
      {"mu_plastic", "mu_n"},          {"gp_sum", "gn_sum"},       {"wg_gp_sum", "wg_gn_sum"},
      {"gr_visc_sum", "gn_sum"},      {"wg_gr_visc_sum", "wg_gn_sum"},
      {"mu_twist", "mu_n"},           {"gtw_sum", "gn_sum"},      {"gtw_visc_sum", "gn_sum"},
      {"twist_spring_power", "gn_sum"}, {"wg_gtw_sum", "wg_gn_sum"}, {"wg_gtw_visc_sum", "wg_gn_sum"},
      {"wg_twist_spring_power", "wg_gn_sum"}, {"gjkr_sum", "gn_sum"},
      // jkr walls were not counted before (a WARNING: their contacts were in
      // no column); region-wall entries were not booked, so a LAMMPS file of
      // a scene where grains entered a region wall restores 0 for what it
      // missed (LIGGGHTS has no region walls: its files hold 0 exactly)
      {"wg_entry_power", "wg_gn_sum"}, {"wg_gjkr_sum", "wg_gn_sum"}};
  for (const auto& a : added)
    if (key == a.first) return a.second;
  return nullptr;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream words(s);
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}
std::string joined(const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) s += (s.empty() ? "" : " ") + k;
  return s;
}
}  // namespace

DissipationStatistics::DissipationStatistics(int profile_bins) : profile(profile_bins) {}

void DissipationStatistics::add(const SampleValues& v, bool detached) {
  using namespace diss;
  // a quantity undefined in this sample (NaN: e.g. mu7 without contact stress)
  // is left out of its own statistics: its mean is over the samples that define it
  for (int k = 0; k < kNumSample; ++k) {
    if (!std::isnan(v.column[k])) stats_[k].add(v.column[k]);
    last_[k] = v.column[k];
  }
  samples_ += 1.0;
  gdot_v_.add(v.gdot_v);
  work_.add(v.contact_work);
  detached_.add(detached ? 1.0 : 0.0);
  if (!std::isnan(v.column[kSigmaYX])) corr_lhs_.add(v.column[kGammadot], v.column[kSigmaYX]);
  const double nc = v.column[kNc];
  if (nc > 0) corr_rhs_.add(nc, v.quantities.total_dissipation / nc);
}

void DissipationStatistics::vector(double* out) const {
  using namespace diss;
  const VectorLayout& at = vector_layout();
  if (samples() == 0) {
    for (int k = 0; k < kVectorSize; ++k) out[k] = std::nan("");
    out[at.extra_at[kSamples]] = 0.0;
    out[at.extra_at[kTimeShare]] = 0.0;
    return;
  }
  for (int k = 0; k < kNumSample; ++k) {  // NaN for a quantity no sample defined
    const bool any = stats_[k].count() > 0;
    out[at.mean_at[k]] = any ? stats_[k].mean() : std::nan("");
    out[at.std_at[k]] = any ? stats_[k].stddev() : std::nan("");
  }
  double extra[kNumExtra];
  for (double& e : extra) e = std::nan("");  // the ones set outside the statistics (the ledger's) stay NaN here
  // undefined ratios (a zero or negative denominator) are NaN, as every column with nothing measured
  auto rel_cov = [](const RunningCovariance& c) {
    const double m = c.mean_x() * c.mean_y();
    return m != 0.0 ? c.covariance() / m : std::nan("");
  };
  auto ratio = [](double a, double b) { return b > 0 ? a / b : std::nan(""); };
  extra[kCorrLhs] = rel_cov(corr_lhs_);
  extra[kCorrRhs] = rel_cov(corr_rhs_);
  extra[kSamples] = samples_;
  extra[kTimeShare] = 0.0;
  const double syy = stats_[kSigmaYY].mean(), syx = stats_[kSigmaYX].mean();
  extra[kMu7OfMeans] = ratio(syx, syy);
  extra[kMu6OfMeans] = ratio(work_.mean(), syy * gdot_v_.mean());
  extra[kLastKinetic] = last_[kKinetic];
  extra[kLastElastic] = last_[kElastic];
  extra[kLastWgElastic] = last_[kWgElastic];
  extra[kLastCohesive] = last_[kCohesiveEnergy];
  extra[kLastWgCohesive] = last_[kWgCohesiveEnergy];
  extra[kDetached] = detached_.mean();
  const double tyy = stats_[kSigmaYYTotal].mean();
  extra[kMuTotalOfMeans] = ratio(stats_[kSigmaYXTotal].mean(), tyy);
  extra[kMu6TotalOfMeans] = ratio(work_.mean(), tyy * gdot_v_.mean());
  extra[kMu7LayerOfMeans] = ratio(stats_[kSigmaYXLayer].mean(), stats_[kSigmaYYLayer].mean());
  for (int k = 0; k < kNumExtra; ++k) out[at.extra_at[k]] = extra[k];
}

std::vector<double> DissipationStatistics::to_array() const {
  const std::string names = joined(diss::sample_keys());
  std::vector<double> out = {kLayoutVersion, static_cast<double>(diss::kNumSample),
                             static_cast<double>(diss::kNumExtra), static_cast<double>(profile.bins()),
                             static_cast<double>(label.size()), static_cast<double>(names.size())};
  put_text(out, label);
  put_text(out, names);
  out.push_back(samples_);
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
  if (n < kHeaderV3 || (in[0] != kLayoutVersion && in[0] != 3))
    return "they were written by another version of compute dissipation (unknown layout)";
  const bool v3 = in[0] == 3;
  const int head_size = v3 ? kHeaderV3 : kHeader;
  if (n < head_size) return "they are truncated";
  const int nfile = count_of(in[1], 100000);
  const int nlabel = count_of(in[4], 4096);
  const int nnames = v3 ? 0 : count_of(in[5], 1 << 20);
  if (nfile < 0 || nlabel < 0 || nnames < 0) return "they are corrupt (header)";
  if (n < head_size + nlabel + nnames + (v3 ? 0 : 1)) return "they are truncated";
  std::string stored, names_text;
  if (!get_text(in + head_size, nlabel, &stored) || !get_text(in + head_size + nlabel, nnames, &names_text))
    return "they are corrupt (label)";
  if (stored != label)
    return "they are the statistics of a compute on " + stored + ", this one is on " + label;
  if (in[3] != profile.bins())
    return "they hold a profile of " + std::to_string(static_cast<long>(in[3])) + " bins, this compute has " +
           std::to_string(profile.bins()) + " (keyword 'profile')";
  // the per-sample keys of the file: version 3 wrote layout 1's, in .def order
  std::vector<std::string> file_keys = split(names_text);
  const std::vector<std::string> keys = sample_keys();
  if (v3) {
    if (nfile != kLayout1Samples || in[2] != kLayout1Extras)
      return "they were written by another version of compute dissipation (other columns)";
    file_keys.assign(keys.begin(), keys.begin() + kLayout1Samples);
  }
  if (static_cast<int>(file_keys.size()) != nfile) return "they are corrupt (key list)";
  std::vector<int> from(kNumSample, -1);  // file position of each current key
  std::vector<int> zero_like(kNumSample, -1);  // a key the file lacks: 0 in the samples of this file key
  for (int k = 0; k < kNumSample; ++k) {
    for (int f = 0; f < nfile; ++f)
      if (file_keys[f] == keys[k]) from[k] = f;
    if (from[k] >= 0) continue;
    const char* like = zero_before_added(keys[k]);
    for (int f = 0; like && f < nfile; ++f)
      if (file_keys[f] == like) zero_like[k] = f;
    if (zero_like[k] < 0)
      return "they hold no statistics of '" + keys[k] + "' (written by an earlier version of compute dissipation)";
  }
  for (const std::string& f : file_keys)
    if (std::find(keys.begin(), keys.end(), f) == keys.end())
      return "they hold statistics of '" + f + "', which this version of compute dissipation does not know";
  constexpr int ks = RunningStats::kArraySize, kc = RunningCovariance::kArraySize;
  const int head = head_size + nlabel + nnames + (v3 ? 0 : 1);
  const int fixed = head + (nfile + 3) * ks + 2 * kc + nfile + 2;
  if (n < fixed) return "they are truncated";
  DissipationStatistics next(profile.bins());
  next.label = label;
  const double* stats = in + head;
  for (int k = 0; k < kNumSample; ++k) {
    if (from[k] < 0) {  // 0 in every sample where its stand-in was defined
      const double zero[ks] = {stats[zero_like[k] * ks], 0.0, 0.0};
      if (!RunningStats::from_array(zero, &next.stats_[k])) return "they are corrupt";
      continue;
    }
    if (!RunningStats::from_array(stats + from[k] * ks, &next.stats_[k])) return "they are corrupt";
  }
  const double* p = stats + nfile * ks;
  for (RunningStats* st : {&next.gdot_v_, &next.work_, &next.detached_}) {
    if (!RunningStats::from_array(p, st)) return "they are corrupt";
    p += ks;
  }
  for (RunningCovariance* c : {&next.corr_lhs_, &next.corr_rhs_}) {
    if (!RunningCovariance::from_array(p, c)) return "they are corrupt";
    p += kc;
  }
  for (int k = 0; k < kNumSample; ++k) next.last_[k] = from[k] >= 0 ? p[from[k]] : 0.0;
  p += nfile;
  next.memory.top_offset = *p++;
  next.memory.bottom_offset = *p++;
  if (!next.profile.from_array(p, n - fixed)) return "their profile part is corrupt";
  next.samples_ = v3 ? next.stats_[0].count() : in[head - 1];
  if (!(next.samples_ >= 0.0) || next.samples_ != std::floor(next.samples_) || !std::isfinite(next.samples_))
    return "they are corrupt (sample count)";
  *this = next;
  return "";
}

}  // namespace friction
