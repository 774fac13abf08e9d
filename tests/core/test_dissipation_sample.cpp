// One sample's assembly (src/core/dissipation_sample.h), the profile
// (dissipation_profile.h) and the statistics (dissipation_statistics.h), on
// hand-built sums with closed-form answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/arg_error.h"
#include "core/dissipation_profile.h"
#include "core/dissipation_sample.h"
#include "core/dissipation_statistics.h"
#include "core/output_layout.h"

using namespace friction;

namespace {
const LayerSpec kWalls{LayerKind::kWalls, {}}, kBox{};
// 1000 grains of d = 1e-3 between walls at y = 0 and 0.02, both walls touched,
// walls moving at -1 and +1: gammadot = 100.
SampleInput cell() {
  SampleInput in;
  in.grains.n = 1000;
  in.grains.solid_volume = 1000 * sphere_volume(0.5e-3);
  in.grains.mass = 2500 * in.grains.solid_volume;
  in.top_grains = {100, 100 * 0.0205, 100 * 1.0};
  in.bottom_grains = {100, 100 * -0.0005, 100 * -1.0};
  in.top_contacts = {50, 50 * 0.02, 50 * 1.0};
  in.bottom_contacts = {40, 40 * 0.0, 40 * -1.0};
  in.n_contacts = 2000;
  in.n_sliding = 500;
  return in;
}
}  // namespace

TEST(DissipationSample, GeometryBetweenWalls) {
  LayerMemory mem;
  const SampleGeometry g = sample_geometry(cell(), kWalls, {-0.01, 0.05}, 1e-4, mem);
  EXPECT_NEAR(g.layer.lo, 0.0, 1e-15);
  EXPECT_NEAR(g.layer.hi, 0.02, 1e-15);
  EXPECT_NEAR(g.d, 1e-3, 1e-15);
  EXPECT_NEAR(g.slab.lo, 1e-3, 1e-15);
  EXPECT_NEAR(g.slab.hi, 0.019, 1e-15);
  EXPECT_NEAR(g.volume, 2e-6, 1e-20);
  EXPECT_NEAR(g.shear_rate, 100.0, 1e-10);
  EXPECT_FALSE(g.detached);
  EXPECT_EQ(g.kinetic_bins.n, 20);
  EXPECT_NEAR(mem.top_offset, -0.0005, 1e-15);
  // without walls: the box, no slab, the profile's slope (stage 2) as the shear rate
  SampleGeometry b = sample_geometry(cell(), kBox, {-0.01, 0.05}, 1e-4, mem);
  EXPECT_DOUBLE_EQ(b.layer.length(), 0.06);
  EXPECT_DOUBLE_EQ(b.slab.length(), 0.06);
  EXPECT_EQ(b.shear_rate, 0.0);
  b.set_profile_slope(30.0);
  EXPECT_EQ(b.shear_rate, 30.0);
  EXPECT_EQ(b.gammadot_profile, 30.0);
  SampleGeometry w = g;
  w.set_profile_slope(30.0);  // between walls the walls give the shear rate
  EXPECT_NEAR(w.shear_rate, 100.0, 1e-10);
  EXPECT_EQ(w.gammadot_profile, 30.0);
}

TEST(DissipationSample, GeometryOfAFixedLayer) {
  LayerMemory mem;
  SampleInput in = cell();
  const LayerSpec fixed{LayerKind::kFixed, {0.002, 0.012}};
  SampleGeometry g = sample_geometry(in, fixed, {-0.01, 0.05}, 1e-4, mem);
  g.set_profile_slope(20.0);
  EXPECT_DOUBLE_EQ(g.layer.lo, 0.002);
  EXPECT_DOUBLE_EQ(g.layer.hi, 0.012);
  EXPECT_DOUBLE_EQ(g.slab.length(), 0.01);    // no wall grains: the slab is the layer
  EXPECT_NEAR(g.volume, 1e-6, 1e-20);
  EXPECT_NEAR(g.shear_rate, 20.0, 1e-9);      // the profile's slope
  const StressWeights w = stress_weights(g, true, 0.0115, 0.0125);
  EXPECT_NEAR(w.layer, 0.5, 1e-12);           // half of it above the layer
  EXPECT_NEAR(w.slab, 0.5, 1e-12);
}

TEST(DissipationSample, GeometryRefusesBadWalls) {
  LayerMemory mem;
  SampleInput in = cell();
  in.top_grains.count = 0;
  EXPECT_THROW(sample_geometry(in, kWalls, {0, 1}, 1, mem), ArgError);
  in = cell();
  in.top_contacts = {10, 10 * -0.01, 10};  // top bound below the bottom
  EXPECT_THROW(sample_geometry(in, kWalls, {0, 1}, 1, mem), ArgError);
}

TEST(DissipationSample, StressWeights) {
  LayerMemory mem;
  const SampleGeometry g = sample_geometry(cell(), kWalls, {-0.01, 0.05}, 1e-4, mem);
  // a wall contact from y = 0.0195 (inside) to 0.0205 (beyond the top bound 0.02)
  const StressWeights w = stress_weights(g, true, 0.0195, 0.0205);
  EXPECT_NEAR(w.layer, 0.5, 1e-12);
  EXPECT_NEAR(w.slab, 0.0, 1e-12);  // the slab ends at 0.019
  const StressWeights n = stress_weights(g, false, 0.0195, 0.0205);  // the box: no fractions
  EXPECT_EQ(n.layer, 1.0);
  EXPECT_EQ(n.slab, 1.0);
  const StressWeights in_slab = stress_weights(g, true, 0.01, 0.0105);  // wholly inside the slab
  EXPECT_EQ(in_slab.layer, 1.0);
  EXPECT_EQ(in_slab.slab, 1.0);
}

TEST(DissipationSample, ValuesTotalStressAndLayer) {
  LayerMemory mem;
  const SampleInput in = cell();
  const SampleGeometry g = sample_geometry(in, kWalls, {-0.01, 0.05}, 1e-4, mem);
  ContactSums c;
  const double v_slab = 1e-4 * 0.018, v_layer = 2e-6;
  c.slab_lf[1][1] = 900.0 * v_slab;    // contact sigma_yy 900 over the slab
  c.slab_lf[1][0] = -360.0 * v_slab;   // shear 360 (top moving +x)
  c.layer_lf[1][1] = 950.0 * v_layer;
  c.layer_lf[1][0] = -400.0 * v_layer;
  c.gamma_n = 1.0, c.gamma_s_actual = 2.0, c.gamma_s_paper = 2.2, c.gamma_t = 0.5, c.stick = -0.1;
  // kinetic: one bin, slab grains of mass 1e-3 with fluctuations giving
  // sum m v'_y^2 = 100 v_slab and sum m v'_x v'_y = -40 v_slab
  std::vector<MomentumSums> all(g.kinetic_bins.n), slab(g.kinetic_bins.n);
  const double m = 1e-3, a = std::sqrt(100 * v_slab / (2 * m)), b = -40 * v_slab / (2 * m * a);
  const double p1[3] = {5.0 + b, a, 0.0}, p2[3] = {5.0 - b, -a, 0.0};
  for (auto* s : {&all[3], &slab[3]}) {
    s->add(m, p1);
    s->add(m, p2);
  }
  const SampleValues v = sample_values(in, g, c, all, slab, 99.0);
  using namespace diss;
  EXPECT_NEAR(v.column[kSigmaYY], 900.0, 1e-9);
  EXPECT_NEAR(v.column[kSigmaYX], 360.0, 1e-9);
  EXPECT_NEAR(v.column[kMu7], 0.4, 1e-12);
  EXPECT_NEAR(v.column[kSigmaYYKin], 100.0, 1e-9);
  EXPECT_NEAR(v.column[kSigmaYXKin], 40.0, 1e-9);
  EXPECT_NEAR(v.column[kSigmaYYTotal], 1000.0, 1e-9);
  EXPECT_NEAR(v.column[kSigmaYXTotal], 400.0, 1e-9);
  EXPECT_NEAR(v.column[kMuTotal], 0.4, 1e-12);
  // Eq. 4 with all the work (1 + 2 + 0.5 - 0.1 = 3.4) over sigma gammadot V
  EXPECT_NEAR(v.column[kMu6], 3.4 / (900.0 * 100.0 * v_layer), 1e-12);
  EXPECT_NEAR(v.column[kMu6Total], 3.4 / (1000.0 * 100.0 * v_layer), 1e-12);
  EXPECT_NEAR(v.column[kSigmaYYLayer], 950.0, 1e-9);
  EXPECT_NEAR(v.column[kMu7Layer], 400.0 / 950.0, 1e-12);
  EXPECT_NEAR(v.column[kTemperature], (2 * m * (a * a + b * b) / 2) / (3 * 2 * m) * 2, 1e-12);
  EXPECT_NEAR(v.column[kLayerH], 0.02, 1e-15);
  EXPECT_EQ(v.column[kGammadotWall], 99.0);
  EXPECT_NEAR(v.contact_work, 3.4, 1e-15);
  EXPECT_NEAR(v.gdot_v, 100.0 * v_layer, 1e-15);
}

TEST(DissipationSample, GranWallColumnsApartFromThePairs) {
  // the fix wall/gran sums go to the wg_* columns only: the pair style's columns
  // (nc, diss, elastic, Z, every mu) do not change with them
  LayerMemory mem;
  SampleInput in = cell();
  const SampleGeometry g = sample_geometry(in, kWalls, {-0.01, 0.05}, 1e-4, mem);
  ContactSums c;
  c.gamma_n = 1.0, c.gamma_s_actual = 2.0, c.gamma_s_paper = 2.2, c.gamma_t = 0.5, c.stick = -0.1;
  c.slab_lf[1][1] = 900.0 * 1e-4 * 0.018;
  const std::vector<MomentumSums> none(g.kinetic_bins.n);
  const SampleValues without = sample_values(in, g, c, none, none, 0.0);
  GranWallSums& w = in.gran_walls;
  w.n_contacts = 40, w.n_sliding = 10, w.elastic = 3e-6, w.gamma_n = 0.25, w.gamma_s_paper = 0.5;
  w.gamma_s_actual = 0.45, w.gamma_t = 0.125, w.stick = -0.03, w.power_in = 0.9;
  w.force[0] = 1.5, w.force[1] = -2.0, w.force[2] = 7.0;
  double flat[GranWallSums::kSize];
  w.to_array(flat);
  const GranWallSums back = GranWallSums::from_array(flat);
  EXPECT_EQ(back.power_in, 0.9);
  EXPECT_EQ(back.force[2], 7.0);
  EXPECT_EQ(back.n_sliding, 10.0);
  const SampleValues with = sample_values(in, g, c, none, none, 0.0);
  using namespace diss;
  for (int k = 0; k < kWgNc; ++k)
    if (!(std::isnan(with.column[k]) && std::isnan(without.column[k])))  // NaN: undefined in both
      EXPECT_EQ(with.column[k], without.column[k]) << kSampleInfo[k].key;
  EXPECT_EQ(with.contact_work, without.contact_work);
  EXPECT_EQ(with.column[kWgNc], 40.0);
  EXPECT_EQ(with.column[kWgSlidingFrac], 0.25);
  EXPECT_EQ(with.column[kWgDiss], 0.25 + 0.45 + 0.125);
  EXPECT_EQ(with.column[kWgGammaSSum], 0.5);
  EXPECT_EQ(with.column[kWgStickPower], -0.03);
  EXPECT_EQ(with.column[kWgElastic], 3e-6);
  EXPECT_EQ(with.column[kWgPowerIn], 0.9);
  EXPECT_EQ(with.column[kWgFy], -2.0);
  for (int k = kWgNc; k < kNumSample; ++k)  // none, but the ratio without contacts: undefined
    if (k == kWgSlidingFrac)
      EXPECT_TRUE(std::isnan(without.column[k]));
    else
      EXPECT_EQ(without.column[k], 0.0) << kSampleInfo[k].key;
}

TEST(DissipationProfile, ContactWeights) {
  const BinGrid g{0.0, 4.0, 4};
  double t = 0, n = 0;
  contact_bin_weights(g, 3.5, 4.5, [&](int b, double wt, double wn) {
    EXPECT_EQ(b, 3);
    t += wt;
    n += wn;
  });
  EXPECT_NEAR(t, 0.5, 1e-15);  // half of the branch vector lies in the layer
  EXPECT_NEAR(n, 1.0, 1e-15);  // normalised: the contact counts once
  int calls = 0;
  contact_bin_weights(g, 5.0, 6.0, [&](int b, double wt, double wn) {  // wholly above: the top bin
    EXPECT_EQ(b, 3);
    EXPECT_EQ(wt, 0.0);
    EXPECT_EQ(wn, 1.0);
    ++calls;
  });
  EXPECT_EQ(calls, 1);
}

TEST(DissipationProfile, ColumnsOfAUniformShear) {
  // 4 bins over [0, 4] (area 1): each bin 10 grains of mass 1, volume 0.25,
  // velocity profile vx = 3 y (bin centres 0.5 .. 3.5), contacts 20 per bin,
  // dissipation 2 per bin, contact stress l_y f_y = 5, l_y f_x = -2 per bin
  ProfileAccumulator p(4);
  SampleGeometry g;
  g.layer = {0.0, 4.0};
  g.area = 1.0;
  g.shear_rate = 3.0;
  std::vector<double> raw(4 * kNumRawFields, 0.0);
  for (int b = 0; b < 4; ++b) {
    double* r = &raw[b * kNumRawFields];
    r[kRawGrains] = 10;
    r[kRawSolidVolume] = 0.25;
    MomentumSums m;
    const double v[3] = {3.0 * (b + 0.5), 0.0, 0.0};
    m.add(10.0, v);
    m.to_array(r + kRawMomentum);
    r[kRawContacts] = 20;
    r[kRawGammaN] = 2.0;
    r[kRawLfYY] = 5.0;
    r[kRawLfYX] = -2.0;
  }
  p.add_sample(raw.data(), g);
  p.add_sample(raw.data(), g);
  std::vector<double> store(4 * profile::kNumColumns);
  double* rows[4];
  for (int b = 0; b < 4; ++b) rows[b] = &store[b * profile::kNumColumns];
  p.columns(rows);
  using namespace profile;
  for (int b = 0; b < 4; ++b) {
    EXPECT_DOUBLE_EQ(rows[b][kY], (b + 0.5) / 4);
    EXPECT_DOUBLE_EQ(rows[b][kGrains], 10.0);
    EXPECT_DOUBLE_EQ(rows[b][kPhi], 0.25);
    EXPECT_DOUBLE_EQ(rows[b][kVx], 3.0 * (b + 0.5));
    EXPECT_NEAR(rows[b][kShearRate], 3.0, 1e-12);  // exact for a linear profile, ends included
    EXPECT_DOUBLE_EQ(rows[b][kTemperature], 0.0);
    EXPECT_DOUBLE_EQ(rows[b][kZ], 4.0);
    EXPECT_DOUBLE_EQ(rows[b][kSigmaYYContact], 5.0);
    EXPECT_DOUBLE_EQ(rows[b][kSigmaYXContact], 2.0);  // flow sense
    EXPECT_DOUBLE_EQ(rows[b][kDissN], 2.0);
    EXPECT_DOUBLE_EQ(rows[b][kWork], 2.0);
    EXPECT_NEAR(rows[b][kMu6Local], 2.0 / (5.0 * 3.0), 1e-14);
    EXPECT_NEAR(rows[b][kMuTotal], 0.4, 1e-14);
  }
  // restart round trip, and a different bin count is refused
  const std::vector<double> a = p.to_array();
  ProfileAccumulator q(4), r3(3);
  EXPECT_TRUE(q.from_array(a.data(), static_cast<int>(a.size())));
  EXPECT_EQ(q.samples(), 2.0);
  EXPECT_FALSE(r3.from_array(a.data(), static_cast<int>(a.size())));
}

TEST(DissipationStatistics, VectorAndRestart) {
  LayerMemory mem;
  const SampleInput in = cell();
  const SampleGeometry g = sample_geometry(in, kWalls, {-0.01, 0.05}, 1e-4, mem);
  ContactSums c;
  c.slab_lf[1][1] = 900.0 * 1e-4 * 0.018;
  c.slab_lf[1][0] = -360.0 * 1e-4 * 0.018;
  std::vector<MomentumSums> none(g.kinetic_bins.n);
  DissipationStatistics st(2);
  st.add(sample_values(in, g, c, none, none, 0.0), false);
  c.slab_lf[1][0] = -540.0 * 1e-4 * 0.018;
  st.add(sample_values(in, g, c, none, none, 0.0), true);
  std::vector<double> vec(diss::kVectorSize);
  st.vector(vec.data());
  using namespace diss;
  EXPECT_NEAR(vec[kMu7], 0.5, 1e-12);                              // mean of 0.4 and 0.6
  const VectorLayout& at = diss::vector_layout();
  EXPECT_NEAR(vec[at.std_at[kMu7]], std::sqrt(0.02), 1e-12);     // their std dev
  EXPECT_EQ(vec[at.extra_at[kSamples]], 2.0);
  EXPECT_NEAR(vec[at.extra_at[kDetached]], 0.5, 1e-15);
  EXPECT_NEAR(vec[at.extra_at[kMuTotalOfMeans]], 0.5, 1e-12);
  const std::vector<double> a = st.to_array();
  DissipationStatistics back(2), other_profile(3);
  EXPECT_EQ(back.from_array(a.data(), static_cast<int>(a.size())), "");
  std::vector<double> vb(diss::kVectorSize);
  back.vector(vb.data());
  for (int k = 0; k < kVectorSize; ++k)
    if (!(std::isnan(vb[k]) && std::isnan(vec[k]))) EXPECT_EQ(vb[k], vec[k]) << k;
  EXPECT_NE(other_profile.from_array(a.data(), static_cast<int>(a.size())).find("profile"), std::string::npos);
  std::vector<double> old = a;
  old[0] = 2;  // an unknown layout version
  EXPECT_NE(back.from_array(old.data(), static_cast<int>(old.size())).find("version"), std::string::npos);
  old = a;
  old[1] = 30;  // a header that disagrees with its key list
  EXPECT_NE(back.from_array(old.data(), static_cast<int>(old.size())).find("corrupt"), std::string::npos);
  EXPECT_NE(back.from_array(a.data(), 10).find("truncated"), std::string::npos);
}

TEST(DissipationStatistics, NothingBeforeTheFirstSampleAndLabels) {
  DissipationStatistics st(3);
  std::vector<double> vec(diss::kVectorSize);
  st.vector(vec.data());
  for (int k = 0; k < diss::kVectorSize; ++k) {
    if (k == diss::vector_layout().extra_at[diss::kSamples] || k == diss::vector_layout().extra_at[diss::kTimeShare])
      EXPECT_EQ(vec[k], 0.0);
    else
      EXPECT_TRUE(std::isnan(vec[k])) << "column " << k + 1;
  }
  std::vector<double> store(3 * profile::kNumColumns);
  double* rows[3] = {&store[0], &store[profile::kNumColumns], &store[2 * profile::kNumColumns]};
  st.profile.columns(rows);
  EXPECT_DOUBLE_EQ(rows[1][profile::kY], 0.5);
  EXPECT_TRUE(std::isnan(rows[1][profile::kPhi]));
  // statistics of one group are not continued by a compute on another
  st.label = "group 'flow', wall walls";
  const std::vector<double> a = st.to_array();
  DissipationStatistics same(3), other(3);
  same.label = st.label;
  other.label = "group 'all', wall walls";
  EXPECT_EQ(same.from_array(a.data(), static_cast<int>(a.size())), "");
  const std::string why = other.from_array(a.data(), static_cast<int>(a.size()));
  EXPECT_NE(why.find("group 'flow'"), std::string::npos) << why;
  EXPECT_NE(why.find("group 'all'"), std::string::npos) << why;
}
