// Named outputs (src/core/output_layout.h): layout 1 against its committed
// snapshot (tests/core/layout1_keys.txt, written from the layout the tools
// published before the freeze), key lookup and keyword `values`, and the
// statistics' restart data restored by key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/arg_error.h"
#include "core/dissipation_args.h"
#include "core/dissipation_statistics.h"
#include "core/output_layout.h"
#include "core/pressure_wall_args.h"

using namespace friction;

namespace {

std::map<std::string, std::vector<std::string>> snapshot() {
  std::ifstream f(FRICTION_LAYOUT1_KEYS);
  std::map<std::string, std::vector<std::string>> out;
  std::string line, section;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line;
      continue;
    }
    out[section].push_back(line);
  }
  return out;
}

void expect_prefix(const std::vector<std::string>& frozen, const OutputLayout& now, const char* what) {
  ASSERT_FALSE(frozen.empty()) << what;
  ASSERT_GE(now.size(), static_cast<int>(frozen.size())) << what << ": keys were removed";
  for (std::size_t k = 0; k < frozen.size(); ++k)
    EXPECT_EQ(now.keys()[k], frozen[k]) << what << ": position " << k + 1 << " moved";
}

}  // namespace

TEST(OutputLayout, Layout1IsFrozen) {
  auto s = snapshot();
  expect_prefix(s["[compute dissipation vector]"], diss::vector_layout().layout, "compute dissipation vector");
  expect_prefix(s["[compute dissipation profile]"], profile_layout(), "compute dissipation profile");
  expect_prefix(s["[fix pressure/wall vector]"], pressure_wall_layout(), "fix pressure/wall vector");
  EXPECT_EQ(static_cast<int>(s["[compute dissipation vector]"].size()), 2 * kLayout1Samples + kLayout1Extras);
  EXPECT_EQ(static_cast<int>(s["[compute dissipation profile]"].size()), kLayout1ProfileColumns);
  EXPECT_EQ(static_cast<int>(s["[fix pressure/wall vector]"].size()), kLayout1WallColumns);
}

TEST(OutputLayout, PositionsOfMeansStdsAndExtras) {
  const diss::VectorLayout& v = diss::vector_layout();
  EXPECT_EQ(v.layout.size(), diss::kVectorSize);
  for (int k = 0; k < diss::kNumSample; ++k) {
    EXPECT_EQ(v.layout.keys()[v.mean_at[k]], diss::kSampleInfo[k].key);
    EXPECT_EQ(v.layout.keys()[v.std_at[k]], std::string(diss::kSampleInfo[k].key) + "_std");
  }
  for (int k = 0; k < diss::kNumExtra; ++k) EXPECT_EQ(v.layout.keys()[v.extra_at[k]], diss::kExtraInfo[k].key);
}

TEST(OutputLayout, FindAndSelect) {
  const OutputLayout& l = diss::vector_layout().layout;
  EXPECT_EQ(l.find("mu7"), 0);
  EXPECT_EQ(l.find("mu7:std"), l.find("mu7_std"));
  EXPECT_EQ(l.find("mu7_of_means"), 2 * kLayout1Samples + diss::kMu7OfMeans);
  EXPECT_EQ(l.find("nosuch"), -1);
  const std::vector<int> sel = l.select({"phi", "mu7:std", "samples"}, "values");
  ASSERT_EQ(sel.size(), 3u);
  EXPECT_EQ(l.keys()[sel[0]], "phi");
  EXPECT_EQ(l.keys()[sel[1]], "mu7_std");
  EXPECT_EQ(l.keys()[sel[2]], "samples");
  try {
    l.select({"phi", "mu8"}, "values");
    FAIL();
  } catch (const ArgError& e) {
    EXPECT_EQ(e.keyword(), "values");
    EXPECT_NE(std::string(e.what()).find("'mu8'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(l.select({"phi", "phi"}, "values"), ArgError);
  EXPECT_THROW(l.select({}, "values"), ArgError);
  const std::string map = l.map_text("c_d", sel);
  EXPECT_EQ(map, "  c_d[1] phi, c_d[2] mu7_std, c_d[3] samples\n");
}

TEST(OutputLayout, NoKeyIsAKeyword) {
  // a list of keys after `values` ends at the next keyword: no key may be one
  for (const std::string& k : diss::vector_layout().layout.keys()) EXPECT_FALSE(is_dissipation_keyword(k)) << k;
  for (const std::string& k : profile_layout().keys()) EXPECT_FALSE(is_dissipation_keyword(k)) << k;
  // fix pressure/wall's keys pressure, vx, shear are its keywords too: in a
  // list they are keys, and the list ends at a keyword that is not a key
  const PressureWallArgs last = parse_pressure_wall_args({"bottom", "b", "top", "t", "pressure", "1", "values",
                                                          "gap", "pressure", "vx"});
  EXPECT_EQ(last.values, (std::vector<std::string>{"gap", "pressure", "vx"}));
  const PressureWallArgs mid = parse_pressure_wall_args({"values", "gap", "bottom", "b", "top", "t", "pressure", "1"});
  EXPECT_EQ(mid.values, (std::vector<std::string>{"gap"}));
  try {
    parse_pressure_wall_args({"bottom", "b", "top", "t", "values", "gap", "pressure", "1"});
    FAIL();
  } catch (const ArgError& e) {
    EXPECT_EQ(e.keyword(), "values");
    EXPECT_NE(std::string(e.what()).find("'1'"), std::string::npos) << e.what();
  }
}

TEST(OutputLayout, ValuesKeywords) {
  const DissipationArgs a = parse_dissipation_args({"every", "10", "values", "mu7", "phi:std", "profile", "4",
                                                    "profile_values", "phi", "vx", "start", "5"});
  EXPECT_EQ(a.values, (std::vector<std::string>{"mu7", "phi:std"}));
  EXPECT_EQ(a.profile_values, (std::vector<std::string>{"phi", "vx"}));
  EXPECT_EQ(a.every, 10);
  EXPECT_EQ(a.start, 5);
  EXPECT_EQ(a.profile_bins, 4);
  auto keyword_of = [](const std::vector<std::string>& args) {
    try {
      parse_dissipation_args(args);
    } catch (const ArgError& e) {
      return e.keyword();
    }
    return std::string("(none)");
  };
  EXPECT_EQ(keyword_of({"values"}), "values");                          // no key
  EXPECT_EQ(keyword_of({"values", "mu7", "every", "5", "values", "Z"}), "values");  // twice
  EXPECT_EQ(keyword_of({"values", "gap"}), "values");                  // a key of the wall fix
  EXPECT_EQ(keyword_of({"profile_values", "phi"}), "profile_values");  // without profile N
  EXPECT_EQ(keyword_of({"profile", "3", "profile_values", "mu7"}), "profile_values");  // not a profile column
  EXPECT_EQ(keyword_of({"timestep_check", "maybe"}), "timestep_check");
  EXPECT_TRUE(parse_dissipation_args({"timestep_check", "error"}).timestep_error);
  EXPECT_FALSE(parse_dissipation_args({}).timestep_error);
  const PressureWallArgs w =
      parse_pressure_wall_args({"bottom", "b", "top", "t", "values", "gap", "sigma_top", "zeta", "2", "pressure", "1000"});
  EXPECT_EQ(w.values, (std::vector<std::string>{"gap", "sigma_top"}));
  EXPECT_THROW(parse_pressure_wall_args({"bottom", "b", "top", "t", "pressure", "1", "values", "mu7"}), ArgError);
}

// ---- statistics restored by key

namespace {

SampleValues sample(double mu7) {
  SampleValues v;
  for (int k = 0; k < diss::kNumSample; ++k) v.column[k] = 0.01 * (k + 1);
  v.column[diss::kMu7] = mu7;
  v.gdot_v = 2.0;
  v.contact_work = 1.0;
  return v;
}

DissipationStatistics filled() {
  DissipationStatistics st;
  st.label = "group 'flow'";
  st.add(sample(0.4), false);
  st.add(sample(0.6), true);
  st.add(sample(0.5), false);
  return st;
}

std::vector<double> vector_of(const DissipationStatistics& st) {
  std::vector<double> v(diss::kVectorSize);
  st.vector(v.data());
  return v;
}

// The version-4 array's parts: header (6), label, names, samples, stats...
struct Parts {
  int nlabel, nnames, head;
};
Parts parts(const std::vector<double>& a) {
  const int nlabel = static_cast<int>(a[4]), nnames = static_cast<int>(a[5]);
  return {nlabel, nnames, 6 + nlabel + nnames + 1};
}

std::string text_of(const std::vector<double>& a, int from, int n) {
  std::string s;
  for (int k = 0; k < n; ++k) s.push_back(static_cast<char>(static_cast<int>(a[from + k])));
  return s;
}

std::vector<double> with_names(const std::vector<double>& a, const std::string& names) {
  const Parts p = parts(a);
  std::vector<double> out(a.begin(), a.begin() + 6 + p.nlabel);
  out[5] = static_cast<double>(names.size());
  for (char c : names) out.push_back(static_cast<unsigned char>(c));
  out.insert(out.end(), a.begin() + 6 + p.nlabel + p.nnames, a.end());
  return out;
}

}  // namespace

TEST(StatisticsRestart, RoundTripAndVersion3) {
  const DissipationStatistics st = filled();
  const std::vector<double> a = st.to_array();
  DissipationStatistics back;
  back.label = st.label;
  ASSERT_EQ(back.from_array(a.data(), static_cast<int>(a.size())), "");
  const std::vector<double> v = vector_of(st), vb = vector_of(back);
  for (int k = 0; k < diss::kVectorSize; ++k)
    if (!(std::isnan(v[k]) && std::isnan(vb[k]))) EXPECT_EQ(vb[k], v[k]) << k;
  // a version 3 file: layout 1's statistics alone, in .def order, no keys, no sample count
  constexpr int ks = RunningStats::kArraySize, kc = RunningCovariance::kArraySize;
  const int n = diss::kNumSample, n1 = kLayout1Samples;
  const Parts p = parts(a);
  std::vector<double> v3 = {3, static_cast<double>(n1), static_cast<double>(kLayout1Extras), a[3], a[4]};
  v3.insert(v3.end(), a.begin() + 6, a.begin() + 6 + p.nlabel);
  const auto stats = a.begin() + p.head;
  v3.insert(v3.end(), stats, stats + n1 * ks);
  v3.insert(v3.end(), stats + n * ks, stats + n * ks + 3 * ks + 2 * kc);  // gdot_v, work, detached; the covariances
  const auto last = stats + n * ks + 3 * ks + 2 * kc;
  v3.insert(v3.end(), last, last + n1);
  v3.insert(v3.end(), last + n, a.end());  // the wall memory, the profile
  DissipationStatistics old;
  old.label = st.label;
  ASSERT_EQ(old.from_array(v3.data(), static_cast<int>(v3.size())), "");
  EXPECT_EQ(old.samples(), 3.0);
  const std::vector<double> vo = vector_of(old);
  const diss::VectorLayout& at = diss::vector_layout();
  for (int k = 0; k < n; ++k) {
    const std::string key = diss::kSampleInfo[k].key;
    if (k < n1) {  // as written
      for (int pos : {at.mean_at[k], at.std_at[k]})
        if (!(std::isnan(v[pos]) && std::isnan(vo[pos]))) EXPECT_EQ(vo[pos], v[pos]) << key;
    } else {  // appended since: 0 in every sample (the scenes version 3 took had no rolling resistance)
      EXPECT_EQ(vo[at.mean_at[k]], 0.0) << key;
      EXPECT_EQ(vo[at.std_at[k]], 0.0) << key;
    }
  }
  for (int e = 0; e < kLayout1Extras; ++e)
    if (e != diss::kTimeShare && !(std::isnan(v[at.extra_at[e]]) && std::isnan(vo[at.extra_at[e]])))
      EXPECT_EQ(vo[at.extra_at[e]], v[at.extra_at[e]]) << diss::kExtraInfo[e].key;
}

TEST(StatisticsRestart, RestoredByKeyNotByPosition) {
  const DissipationStatistics st = filled();
  const std::vector<double> a = st.to_array();
  const Parts p = parts(a);
  // swap the names and the statistics of the first two keys: the same statistics
  std::string names = text_of(a, 6 + p.nlabel, p.nnames);
  const std::string k0 = diss::kSampleInfo[0].key, k1 = diss::kSampleInfo[1].key;
  ASSERT_EQ(names.compare(0, k0.size() + 1 + k1.size(), k0 + " " + k1), 0);
  names = k1 + " " + k0 + names.substr(k0.size() + 1 + k1.size());
  std::vector<double> swapped = with_names(a, names);
  constexpr int ks = RunningStats::kArraySize;
  for (int k = 0; k < ks; ++k) std::swap(swapped[p.head + k], swapped[p.head + ks + k]);
  const int last = p.head + (diss::kNumSample + 3) * ks + 2 * RunningCovariance::kArraySize;
  std::swap(swapped[last], swapped[last + 1]);
  DissipationStatistics back;
  back.label = st.label;
  ASSERT_EQ(back.from_array(swapped.data(), static_cast<int>(swapped.size())), "");
  EXPECT_EQ(vector_of(back)[0], vector_of(st)[0]);
  EXPECT_EQ(vector_of(back)[1], vector_of(st)[1]);
  // a key missing from the file, or one this version does not know: refused by name
  std::string renamed = text_of(a, 6 + p.nlabel, p.nnames);
  renamed.replace(0, k0.size(), "mu9");
  const std::vector<double> unknown = with_names(a, renamed);
  const std::string why = back.from_array(unknown.data(), static_cast<int>(unknown.size()));
  EXPECT_NE(why.find("'" + k0 + "'"), std::string::npos) << why;
}

TEST(StatisticsRestart, CountsCheckedBeforeReading) {
  const std::vector<double> a = filled().to_array();
  DissipationStatistics back;
  back.label = "group 'flow'";
  for (int k : {1, 4, 5}) {  // key count, label length, names length beyond the data
    std::vector<double> bad = a;
    bad[k] = 1e9;
    EXPECT_NE(back.from_array(bad.data(), static_cast<int>(bad.size())), "") << k;
    bad[k] = -3;
    EXPECT_NE(back.from_array(bad.data(), static_cast<int>(bad.size())), "") << k;
    bad[k] = 2.5;
    EXPECT_NE(back.from_array(bad.data(), static_cast<int>(bad.size())), "") << k;
  }
  for (int n = 0; n < static_cast<int>(a.size()); n += 7)  // every truncation is refused
    EXPECT_NE(back.from_array(a.data(), n), "") << n;
}

TEST(StatisticsNaN, UndefinedSamplesLeftOutOfTheirColumn) {
  DissipationStatistics st;
  st.add(sample(0.4), false);
  st.add(sample(std::nan("")), false);  // mu7 undefined in this sample
  st.add(sample(0.6), false);
  const std::vector<double> v = vector_of(st);
  const diss::VectorLayout& at = diss::vector_layout();
  EXPECT_EQ(v[at.extra_at[diss::kSamples]], 3.0);
  EXPECT_NEAR(v[at.mean_at[diss::kMu7]], 0.5, 1e-15);  // over the two samples that define it
  EXPECT_NEAR(v[at.std_at[diss::kMu7]], std::sqrt(0.02), 1e-15);
  DissipationStatistics none;
  SampleValues undefined = sample(std::nan(""));
  undefined.column[diss::kSigmaYY] = 0.0;  // no contact stress: mu7 undefined, and mu7_of_means
  none.add(undefined, false);
  EXPECT_TRUE(std::isnan(vector_of(none)[at.mean_at[diss::kMu7]]));
  // a ratio of means with a zero denominator is NaN, not 0
  EXPECT_TRUE(std::isnan(vector_of(none)[at.extra_at[diss::kMu7OfMeans]]));
}
