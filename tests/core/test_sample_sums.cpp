// The per-rank sums of a sample (src/core/sample_sums.h): the flat form for
// the MPI reduction (two ranks' arrays summed = one rank holding all), the
// slab/layer weights of the contacts, the profile's raw sums, and the
// shear-rate slope of a layer far from y = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "core/force_check.h"
#include "core/sample_sums.h"

using namespace friction;

namespace {

// A layer [0, 0.02] between walls, slab [0.001, 0.019], 20 kinetic bins.
SampleGeometry walls_geometry(double y0 = 0.0) {
  SampleGeometry g;
  g.layer = {y0, y0 + 0.02};
  g.slab = {y0 + 0.001, y0 + 0.019};
  g.area = 1e-4;
  g.volume = 2e-6;
  g.d = 1e-3;
  g.walls = true;
  g.kinetic_bins = {g.layer.lo, g.layer.hi, 20};
  return g;
}

struct Grain {
  double y, m, r, v[3];
};
struct Contact {
  ContactRates rates;
  double y_i, delta[3], f[3];
};

std::vector<Grain> grains(double y0) {
  std::vector<Grain> out;
  for (int k = 0; k < 40; ++k) {
    const double y = y0 + 0.0005 * k + 0.00025;
    out.push_back({y, 1e-3 * (1 + k % 3), 5e-4, {30.0 * (y - y0) - 0.3 + 0.01 * (k % 5), 0.1 * (k % 2), 0.0}});
  }
  return out;
}

std::vector<Contact> contacts(double y0) {
  std::vector<Contact> out;
  for (int k = 0; k < 30; ++k) {
    Contact c;
    c.rates = {1.0 + k, 0.5 * k, 0.4 * k, 0.01 * k, -0.02 * k};
    // every rate a value of its own (each must survive the flat form's reduction)
    c.rates.gamma_r = 0.03 * k, c.rates.roll_spring_power = -0.004 * k, c.rates.gamma_p = 0.05 * k;
    c.rates.gamma_r_visc = 0.006 * k, c.rates.gamma_tw = 0.07 * k, c.rates.gamma_tw_visc = 0.008 * k;
    c.rates.twist_spring_power = -0.009 * k;
    c.y_i = y0 + 0.0007 * k;  // some near the walls, some wholly inside the slab
    c.delta[0] = 2e-4, c.delta[1] = (k % 2 ? 1 : -1) * 9e-4, c.delta[2] = 1e-4;
    c.f[0] = -0.3, c.f[1] = 1.0 + 0.1 * k, c.f[2] = 0.05;
    out.push_back(c);
  }
  return out;
}

void fill(SecondStageSums& s, const std::vector<Grain>& gs, const std::vector<Contact>& cs, int part, int parts) {
  for (std::size_t k = 0; k < gs.size(); ++k)
    if (static_cast<int>(k) % parts == part) s.add_grain(gs[k].y, gs[k].m, gs[k].r, gs[k].v);
  for (std::size_t k = 0; k < cs.size(); ++k)
    if (static_cast<int>(k) % parts == part) s.add_contact(cs[k].rates, cs[k].y_i, cs[k].delta, cs[k].f);
}

}  // namespace

TEST(SampleSums, TwoRanksReduceToOne) {
  const SampleGeometry g = walls_geometry();
  const auto gs = grains(0.0);
  const auto cs = contacts(0.0);
  SecondStageSums one(g, true, 4), a(g, true, 4), b(g, true, 4), reduced(g, true, 4);
  fill(one, gs, cs, 0, 1);
  fill(a, gs, cs, 0, 2);
  fill(b, gs, cs, 1, 2);
  std::vector<double> x(a.size()), y(b.size()), all(one.size()), sum(a.size());
  ASSERT_EQ(a.size(), one.size());
  a.to_array(x.data());
  b.to_array(y.data());
  one.to_array(all.data());
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = x[k] + y[k];
  reduced.from_array(sum.data());
  const ContactSums c1 = one.contacts(), c2 = reduced.contacts();
  // every rate summed over the two "ranks" (the twisting ones were left out of the flat form once)
  const std::pair<const char*, double ContactSums::*> rates[] = {
      {"gamma_n", &ContactSums::gamma_n},   {"gamma_s_paper", &ContactSums::gamma_s_paper},
      {"gamma_s_actual", &ContactSums::gamma_s_actual}, {"gamma_t", &ContactSums::gamma_t},
      {"stick", &ContactSums::stick},       {"gamma_r", &ContactSums::gamma_r},
      {"roll_spring", &ContactSums::roll_spring}, {"gamma_p", &ContactSums::gamma_p},
      {"gamma_r_visc", &ContactSums::gamma_r_visc}, {"gamma_tw", &ContactSums::gamma_tw},
      {"gamma_tw_visc", &ContactSums::gamma_tw_visc}, {"twist_spring", &ContactSums::twist_spring}};
  for (const auto& r : rates) {
    EXPECT_NE(c1.*r.second, 0.0) << r.first;
    EXPECT_NEAR(c2.*r.second, c1.*r.second, 1e-12 * (1 + std::fabs(c1.*r.second))) << r.first;
  }
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      EXPECT_NEAR(c2.slab_lf[p][q], c1.slab_lf[p][q], 1e-15);
      EXPECT_NEAR(c2.layer_lf[p][q], c1.layer_lf[p][q], 1e-15);
    }
  EXPECT_NEAR(reduced.profile_slope(), one.profile_slope(), 1e-9);
  for (std::size_t k = 0; k < all.size(); ++k) EXPECT_NEAR(sum[k], all[k], 1e-12 * (1 + std::fabs(all[k]))) << k;
  // the slab's kinetic sums are all grains' minus those outside the slab
  const auto slab = reduced.kinetic_slab();
  double m_slab = 0, m_all = 0, m_expected = 0;
  for (std::size_t b2 = 0; b2 < slab.size(); ++b2) {
    m_slab += slab[b2].m;
    m_all += reduced.kinetic_all()[b2].m;
  }
  for (const Grain& gr : gs) {
    if (gr.y >= g.slab.lo && gr.y <= g.slab.hi) m_expected += gr.m;
  }
  EXPECT_NEAR(m_slab, m_expected, 1e-15);
  EXPECT_GT(m_all, m_slab);
}

TEST(SampleSums, ContactWeightsSlabAndLayer) {
  const SampleGeometry g = walls_geometry();
  SecondStageSums s(g, true, 0);
  const ContactRates r{};
  const double f[3] = {0.0, 2.0, 0.0};
  // a contact from 0.0195 to 0.0205: none of it in the slab (which ends at
  // 0.019), half of it in the layer (which ends at 0.02)
  const double d[3] = {0.0, -0.001, 0.0};
  s.add_contact(r, 0.0195, d, f);
  // one wholly inside the slab: weight 1 in both
  const double d2[3] = {0.0, 0.001, 0.0};
  s.add_contact(r, 0.0105, d2, f);
  const ContactSums c = s.contacts();
  EXPECT_NEAR(c.slab_lf[1][1], 0.001 * 2.0, 1e-18);
  EXPECT_NEAR(c.layer_lf[1][1], 0.001 * 2.0 + 0.5 * -0.001 * 2.0, 1e-18);
  SecondStageSums box(g, false, 0);  // the box: no fractions
  box.add_contact(r, 0.0195, d, f);
  EXPECT_NEAR(box.contacts().slab_lf[1][1], -0.001 * 2.0, 1e-18);
}

TEST(SampleSums, SlopeOfALayerFarFromZero) {
  // the same layer at y0 = 0 and at y0 = 1e6: the least-squares slope of
  // v_x(y) must not change. Raw moments about y = 0 (sum y^2 / n - ybar^2)
  // lose every digit at 1e6 (ybar^2 ~ 1e12, the variance ~ 3e-5): the old
  // formula's value is computed here to show it.
  const auto near = grains(0.0), far = grains(1e6);
  SecondStageSums s0(walls_geometry(0.0), true, 0), s1(walls_geometry(1e6), true, 0);
  double n = 0, sy = 0, svx = 0, syy = 0, syvx = 0;
  for (std::size_t k = 0; k < near.size(); ++k) {
    s0.add_grain(near[k].y, near[k].m, near[k].r, near[k].v);
    s1.add_grain(far[k].y, far[k].m, far[k].r, far[k].v);
    const double y = far[k].y, vx = far[k].v[0];
    n += 1, sy += y, svx += vx, syy += y * y, syvx += y * vx;
  }
  const double slope = s0.profile_slope();
  EXPECT_NEAR(slope, 30.0, 0.5);  // the profile is 30 (y - y0) plus a small scatter
  EXPECT_NEAR(s1.profile_slope(), slope, 1e-6 * std::fabs(slope));
  const double ybar = sy / n, var = syy / n - ybar * ybar;
  const double raw = var > 0 ? (syvx / n - ybar * svx / n) / var : 0.0;
  EXPECT_GT(std::fabs(raw - slope), 0.1 * std::fabs(slope)) << "raw moments happened to survive: " << raw;
}

TEST(SampleSums, Stage1RoundTrip) {
  SampleInput in;
  const double v[3] = {1.0, 2.0, 3.0}, w[3] = {10.0, 0.0, 0.0};
  add_group_grain(in, 2.0, 0.5, v, w);
  add_wall_grain(in, 0, 3.0, 4.0);
  add_wall_grain(in, 1, -3.0, -4.0);
  in.n_contacts = 7;
  in.gran_walls.power_in = 0.25;
  std::vector<double> flat(stage1_size());
  stage1_to_array(in, flat.data());
  const SampleInput back = stage1_from_array(flat.data());
  EXPECT_EQ(back.grains.n, 1.0);
  EXPECT_DOUBLE_EQ(back.grains.solid_volume, sphere_volume(0.5));
  EXPECT_DOUBLE_EQ(back.grains.kinetic, 0.5 * 2.0 * 14.0 + 0.5 * 0.4 * 2.0 * 0.25 * 100.0);
  EXPECT_EQ(back.top_grains.y_sum, 3.0);
  EXPECT_EQ(back.bottom_grains.vx_sum, -4.0);
  EXPECT_EQ(back.n_contacts, 7.0);
  EXPECT_EQ(back.gran_walls.power_in, 0.25);
}

TEST(ForceCheck, WorstGrainRelativeToTheLargestForce) {
  // three grains (tags 1..3), the third not compared; grain 2 is off by 1e-6 of the largest force (|f| = 5)
  const std::vector<double> engine = {3, 4, 0, 0, 1, 0, 100, 0, 0};
  std::vector<double> ours = engine;
  ours[4] += 5e-6;
  ours[6] = -100;  // not compared
  const std::vector<double> checked = {1, 1, 0};
  const ForceCheck r = compare_forces(ours, engine, checked);
  EXPECT_EQ(r.checked, 2);
  EXPECT_DOUBLE_EQ(r.scale, 5.0);
  EXPECT_NEAR(r.worst, 1e-6, 1e-12);
  EXPECT_EQ(r.worst_tag, 2);
  EXPECT_FALSE(r.passed());
  ours[4] = engine[4] + 5e-10;  // 1e-10 of the largest force: round-off
  EXPECT_TRUE(compare_forces(ours, engine, checked).passed());
  ours[0] = std::nan("");  // a NaN is the worst
  const ForceCheck n = compare_forces(ours, engine, checked);
  EXPECT_FALSE(n.passed());
  EXPECT_EQ(n.worst_tag, 1);
  EXPECT_TRUE(compare_forces({}, {}, {}).passed());  // nothing to compare
}
