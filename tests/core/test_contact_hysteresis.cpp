// hooke/hysteresis (contact_normal.h, hysteresis_force) against closed forms
// of the Walton-Braun / Luding law: each branch's force, the stored energy's
// continuity where the branches meet, the plastic slope against the energy's
// derivative along a branch (central differences) and the loss of a
// load-unload cycle against 1/2 kn d^2 (1 - kn/k2); then its place in a
// contact (no limitForce, the energy, Gamma_p).
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace friction;

namespace {
constexpr double kKn = 1000.0, kReff = 1e-3, kK2 = 3.0, kKc = 0.5, kPhi = 0.01;
const double kLim = kK2 / (kK2 - 1.0) * kPhi * 2 * kReff;  // deltaMaxLim = 3e-5
HysteresisForce hys(double deltan, double stored, double kc = kKc) {
  return hysteresis_force(kKn, deltan, stored, kReff, kK2, kc, kPhi);
}
double k2_of(double delta_max) { return delta_max >= kLim ? kK2 * kKn : kKn + (kK2 - 1) * kKn * delta_max / kLim; }
}  // namespace

TEST(HysteresisModel, Names) {
  NormalLaw law = NormalLaw::kHertz;
  ASSERT_TRUE(normal_law_from_name("hooke/hysteresis", &law));
  EXPECT_EQ(law, NormalLaw::kHookeHysteresis);
  EXPECT_STREQ(normal_law_name(NormalLaw::kHookeHysteresis), "hooke/hysteresis");
  EXPECT_FALSE(normal_law_from_name("thornton_ning", &law));  // refused by name
  EXPECT_EQ(elastic_energy_factor(NormalLaw::kHookeHysteresis), 0.0);  // its energy is per contact
}

TEST(HysteresisModel, EachBranchIsItsLine) {
  EXPECT_NEAR(kLim, 3e-5, 1e-20);
  // loading: deltan beyond the stored maximum
  HysteresisForce h = hys(1e-5, 0.4e-5);
  EXPECT_DOUBLE_EQ(h.f, kKn * 1e-5);
  EXPECT_DOUBLE_EQ(h.delta_max, 1e-5);
  EXPECT_DOUBLE_EQ(h.k2, k2_of(1e-5));
  EXPECT_GT(h.plastic_slope, 0.0);
  // un-/reloading below the maximum: the k2 line through (deltaMax, kn deltaMax)
  h = hys(0.8e-5, 1e-5);
  EXPECT_DOUBLE_EQ(h.f, k2_of(1e-5) * (0.8e-5 - 1e-5) + kKn * 1e-5);
  EXPECT_EQ(h.plastic_slope, 0.0);
  EXPECT_DOUBLE_EQ(h.delta_max, 1e-5);
  // adhesive: the k2 line would pull harder than kc deltan
  const double d = 0.1e-5;
  ASSERT_LT(k2_of(1e-5) * (d - 1e-5) + kKn * 1e-5, -kKc * kKn * d);
  h = hys(d, 1e-5);
  EXPECT_DOUBLE_EQ(h.f, -kKc * kKn * d);
  const double c = 4 * (kKn + kKc * kKn) * kLim / (kK2 * kKn - kKn);
  EXPECT_DOUBLE_EQ(h.delta_max, 0.5 * (d + std::sqrt(d * d + c * d)));
  // the moved maximum puts the k2 line through the adhesive force
  EXPECT_NEAR(k2_of(h.delta_max) * (d - h.delta_max) + kKn * h.delta_max, h.f, 1e-12 * kKn * d);
  EXPECT_LT(h.plastic_slope, 0.0);  // a loss while deltan shrinks
  // beyond deltaMaxLim: the k2Max line, elastic
  h = hys(4e-5, 5e-5);
  EXPECT_DOUBLE_EQ(h.f, kK2 * kKn * (4e-5 - kLim) + kKn * kLim);
  EXPECT_EQ(h.plastic_slope, 0.0);
}

TEST(HysteresisModel, StoredEnergyIsContinuousWhereBranchesMeet) {
  // U = f^2 / 2 k2 of the line the contact is on; one side of each meeting point against the other
  const double eps = 1e-9;
  const double dm = 1.2e-5;
  // loading -> unloading at deltaMax
  EXPECT_NEAR(hys(dm, 0.0).energy, hys(dm * (1 - eps), dm).energy, 1e-6 * hys(dm, 0.0).energy);
  // unloading -> adhesive where the k2 line meets -kc deltan: deltan* = deltaMax (k2 - kn) / (k2 + kc kn)
  const double k2 = k2_of(dm), dstar = dm * (k2 - kKn) / (k2 + kKc * kKn);
  const HysteresisForce above = hys(dstar * (1 + eps), dm), below = hys(dstar * (1 - eps), dm);
  EXPECT_NEAR(above.energy, below.energy, 1e-6 * above.energy);
  EXPECT_NEAR(above.f, below.f, 1e-6 * std::fabs(above.f));
  // loading across deltaMaxLim
  EXPECT_NEAR(hys(kLim * (1 - eps), 0.0).energy, hys(kLim * (1 + eps), 0.0).energy, 1e-6 * hys(kLim, 0.0).energy);
}

TEST(HysteresisModel, PlasticSlopeIsForceLessTheEnergysSlopeAlongTheBranch) {
  for (double d : {2e-6, 1e-5, 2.5e-5}) {  // loading: deltaMax follows deltan
    const double h = 1e-4 * d;
    const double du = (hys(d + h, d + h).energy - hys(d - h, d - h).energy) / (2 * h);
    const HysteresisForce f = hys(d, d);
    EXPECT_NEAR(f.plastic_slope, f.f - du, 1e-6 * f.f) << d;
  }
  for (double d : {2e-7, 1e-6}) {  // adhesive, from a large maximum: deltaMax(deltan) on the branch
    const double h = 1e-4 * d;
    const HysteresisForce f = hys(d, 2e-5), up = hys(d + h, 2e-5), down = hys(d - h, 2e-5);
    ASSERT_EQ(f.f, -kKc * kKn * d);
    ASSERT_EQ(up.f, -kKc * kKn * (d + h));
    const double du = (up.energy - down.energy) / (2 * h);
    EXPECT_NEAR(f.plastic_slope, f.f - du, 1e-6 * std::fabs(f.f)) << d;
  }
}

TEST(HysteresisModel, ACycleLosesHalfKnDeltaSquaredTimesOneMinusKnOverK2) {
  // load from 0 to d1 (below deltaMaxLim), then unload along k2: the loss is
  // the loading work 1/2 kn d1^2 less the energy given back, kn^2 d1^2 / (2 k2)
  // = the integral of plastic_slope over the loading (Simpson, 2000 intervals)
  const double d1 = 2e-5, n = 2000;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double d = d1 * k / n;
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    integral += w * (d > 0 ? hys(d, d).plastic_slope : 0.0);
  }
  integral *= d1 / n / 3;
  const double loss = 0.5 * kKn * d1 * d1 * (1 - kKn / k2_of(d1));
  EXPECT_NEAR(integral, loss, 1e-9 * loss);
  EXPECT_NEAR(hys(d1, d1).energy, 0.5 * kKn * d1 * d1 - loss, 1e-12 * loss);
}

TEST(HysteresisModel, AContactHasNoLimitForceAndCountsGammaP) {
  ContactInput in;
  in.delta[0] = 0.00099;  // two 1 mm grains 10 um into each other
  in.radi = in.radj = 0.0005;
  in.mi = in.mj = 1.3e-6;
  in.v_i[0] = 0.05;  // separating
  in.normal_history = 2.5e-5;  // came from deeper: unloading, then adhesive
  ContactLaw p;
  p.normal = NormalLaw::kHookeHysteresis;
  p.y_eff = 2.7e7;
  p.log_e = std::log(0.5);
  p.char_vel = 0.5;
  p.mu = 0.3;
  p.k2max_ratio = 3.0;
  p.kc_ratio = 0.5;
  p.phi_f = 0.05;
  p.limit_force = true;  // registered by hooke, not used by hooke/hysteresis
  const ContactForcePass c = contact_force_pass(in, p);
  ASSERT_TRUE(c.in_contact);
  const HysteresisForce h = hysteresis_force(c.kn, c.deltan, in.normal_history, 0.25e-3, 3.0, 0.5, 0.05);
  EXPECT_EQ(c.fn_elastic, h.f);
  EXPECT_LT(c.fn, 0.0);  // attractive and damped, not clipped
  EXPECT_FALSE(c.force_limited);
  EXPECT_EQ(c.hysteresis_energy, h.energy);
  EXPECT_EQ(elastic_energy(p.normal, c), h.energy);
  const ContactRates r = rates_at_force_pass(in, c);
  // separating on the adhesive branch: a loss (-plastic_slope vn > 0)
  ASSERT_GT(-h.plastic_slope * c.vn, 0.0);
  EXPECT_NEAR(r.gamma_p, -h.plastic_slope * c.vn, 1e-15 * std::fabs(h.plastic_slope * c.vn));
}
