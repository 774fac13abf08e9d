// The hertz/stiffness + tangential history kernel, and the rates of its force
// pass (rates_at_force_pass, contact_power.h), against closed forms written
// here independently (the paper's form F_n^m = R* k_n delta^1.5, etc.).
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_power.h"
#include "core/contact_law.h"

using friction::ContactRates;
using friction::hertz_history_force_pass;
using friction::ContactInput;
using friction::ContactForcePass;
using friction::ContactLaw;
using friction::rates_at_force_pass;
using friction::total_force;

namespace {
constexpr double kRel = 1e-12;

ContactLaw params() {
  ContactLaw p;
  p.k_n = 1e5;
  p.k_t = 5e4;
  p.gamma_n = 10.0;
  p.gamma_t = 4.0;
  p.mu = 0.5;
  return p;
}

// Unit spheres of mass 2 (meff = 1), centres 1.99 apart along axis `ax`:
// overlap 0.01, R* = sqrt(1/2), sqrt(delta) R* = sqrt(0.005).
ContactInput pair_along(int ax) {
  ContactInput in;
  in.delta[ax] = 1.99;
  in.radi = in.radj = 1.0;
  in.mi = in.mj = 2.0;
  return in;
}

void expect_rel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

struct Force {
  double f[3];
};
Force total(const ContactForcePass& c) {
  Force t;
  total_force(c, t.f);
  return t;
}
}  // namespace

TEST(HertzHistoryContact, SeparatedPairIsNotInContact) {
  ContactInput in = pair_along(0);
  in.delta[0] = 2.0;  // touching exactly: LIGGGHTS needs rsq < radsum^2
  const ContactForcePass c = hertz_history_force_pass(in, params());
  EXPECT_FALSE(c.in_contact);
  EXPECT_EQ(total(c).f[0], 0.0);
  EXPECT_EQ(rates_at_force_pass(in, c).gamma_n, 0.0);
}

TEST(HertzHistoryContact, HeadOnApproachNormalForceAndDissipation) {
  ContactInput in = pair_along(0);
  in.v_i[0] = -0.5;  // i (at +x) moves towards j: approach speed 1
  in.v_j[0] = 0.5;
  const ContactLaw p = params();
  const ContactForcePass c = hertz_history_force_pass(in, p);
  const ContactRates r = rates_at_force_pass(in, c);
  const Force f = total(c);
  ASSERT_TRUE(c.in_contact);
  const double rstar = std::sqrt(1.0 * 1.0 / (1.0 + 1.0));
  const double delta = 0.01;
  const double f_el = rstar * p.k_n * std::pow(delta, 1.5);     // 70.71...
  const double f_v = std::sqrt(delta) * rstar * 1.0 * p.gamma_n * 1.0;  // meff 1, |vn| 1
  EXPECT_DOUBLE_EQ(c.en[0], 1.0);
  expect_rel(c.deltan, delta, "deltan");
  EXPECT_DOUBLE_EQ(c.vn, -1.0);  // negative when approaching
  expect_rel(c.fn_elastic, f_el, "fn_elastic");
  expect_rel(c.fn_viscous, f_v, "fn_viscous");  // resists approach: repulsive
  expect_rel(f.f[0], f_el + f_v, "f_total");  // on i, pushes i to +x
  EXPECT_EQ(f.f[1], 0.0);
  // Dissipation gamman vn^2 = f_v * 1; viscous power f_n^v . (vn en) is its negative.
  expect_rel(r.gamma_n, f_v, "gamma_n");
  expect_rel(c.fn_viscous * c.vn, -f_v, "viscous_power");
  EXPECT_FALSE(c.sliding);  // zero history; vt = 0 up to round-off (en_x = 1.99/1.99)
  EXPECT_EQ(r.gamma_s_paper, 0.0);
  EXPECT_NEAR(r.gamma_t_damp, 0.0, 1e-25);
}

TEST(HertzHistoryContact, SeparatingPairWithAndWithoutLimitForce) {
  ContactInput in = pair_along(0);
  in.v_i[0] = 200.0;  // vn = +200: damping pulls harder than the spring pushes
  ContactLaw p = params();
  const double pk = std::sqrt(0.005);          // sqrt(reff delta)
  const double f_el = pk * p.k_n * 0.01;       // 70.7
  const double gamman = pk * 1.0 * p.gamma_n;  // 0.707
  ASSERT_LT(f_el - gamman * 200.0, 0.0);
  ContactForcePass c = hertz_history_force_pass(in, p);
  expect_rel(c.fn, f_el - gamman * 200.0, "fn attractive");
  expect_rel(rates_at_force_pass(in, c).gamma_n, gamman * 200.0 * 200.0, "gamma_n");
  EXPECT_FALSE(c.force_limited);

  p.limit_force = true;
  c = hertz_history_force_pass(in, p);
  EXPECT_TRUE(c.force_limited);
  EXPECT_EQ(c.fn, 0.0);
  expect_rel(c.fn_viscous, -f_el, "clipped viscous part");
  // Energy lost = released elastic energy rate f_el * vn (no work done).
  expect_rel(rates_at_force_pass(in, c).gamma_n, f_el * 200.0, "gamma_n clipped");
}

TEST(HertzHistoryContact, StickingContactHasSpringAndDampingForce) {
  ContactInput in = pair_along(1);  // i above j, en = +y
  in.v_i[0] = 0.3;
  in.shear[0] = 1e-4;
  const ContactLaw p = params();
  const ContactForcePass c = hertz_history_force_pass(in, p);
  const ContactRates r = rates_at_force_pass(in, c);
  const double pk = std::sqrt(0.005);
  const double kt = pk * p.k_t, gammat = pk * 1.0 * p.gamma_t;
  ASSERT_LT(kt * 1e-4, p.mu * pk * p.k_n * 0.01);  // well inside the cone
  EXPECT_FALSE(c.sliding);
  expect_rel(c.vtr[0], 0.3, "vt");
  expect_rel(c.f_t[0], -kt * 1e-4 - gammat * 0.3, "f_t");
  EXPECT_EQ(c.f_t[1], 0.0);
  EXPECT_EQ(c.f_t[2], 0.0);
  expect_rel(r.gamma_t_damp, gammat * 0.09, "gamma_t_damp");
  EXPECT_EQ(r.gamma_s_paper, 0.0);
  EXPECT_EQ(r.gamma_s_actual, 0.0);
  EXPECT_EQ(r.gamma_n, 0.0);  // vn = 0

  ContactLaw off = p;
  off.tangential_damping = false;
  const ContactForcePass c2 = hertz_history_force_pass(in, off);
  expect_rel(c2.f_t[0], -kt * 1e-4, "f_t undamped");
  EXPECT_EQ(rates_at_force_pass(in, c2).gamma_t_damp, 0.0);
}

TEST(HertzHistoryContact, SlidingContactRescaledToTheCap) {
  ContactInput in = pair_along(1);  // en = +y, vn = 0
  in.v_i[0] = 0.3;
  in.v_i[2] = 0.4;  // |vt| = 0.5
  const ContactLaw p = params();
  const double pk = std::sqrt(0.005);
  const double kt = pk * p.k_t, fn = pk * p.k_n * 0.01, cap = p.mu * fn;
  // LIGGGHTS' update: an over-stretched history along (cos, 0, sin), then
  // Ft = -kt shear * cap/(kt|shear|) and shear = -Ft/kt stored.
  const double c = std::cos(0.3), s = std::sin(0.3);
  const double pre[3] = {3.0 * cap / kt * c, 0.0, 3.0 * cap / kt * s};
  const double mag = std::sqrt(pre[0] * pre[0] + pre[2] * pre[2]);
  for (int k = 0; k < 3; ++k) in.shear[k] = -(-kt * pre[k] * (cap / (kt * mag))) / kt;
  const ContactForcePass fp = hertz_history_force_pass(in, p);
  const ContactRates r = rates_at_force_pass(in, fp);
  EXPECT_TRUE(fp.sliding);
  expect_rel(fp.f_t[0], -cap * c, "f_t x");
  expect_rel(fp.f_t[2], -cap * s, "f_t z");
  expect_rel(r.gamma_s_paper, cap * 0.5, "gamma_s_paper");
  expect_rel(r.gamma_s_actual, cap * (0.3 * c + 0.4 * s), "gamma_s_actual");
  EXPECT_LT(r.gamma_s_actual, r.gamma_s_paper);  // Ft not antiparallel to vt
  EXPECT_EQ(r.gamma_t_damp, 0.0);  // no damping term in the sliding branch
  expect_rel(total(fp).f[1], fn, "normal");

  // Round-off either side of the cap: still sliding; clearly inside: sticking.
  for (double f : {1.0 - 1e-12, 1.0 + 1e-12, 1.0 - 1e-6}) {
    ContactInput in2 = in;
    for (double& x : in2.shear) x *= f;
    const bool want = f != 1.0 - 1e-6;
    EXPECT_EQ(hertz_history_force_pass(in2, p).sliding, want) << f;
  }
  // A history that was not rescaled (shearupdate off) is capped as LIGGGHTS does.
  ContactInput raw = in;
  for (int k = 0; k < 3; ++k) raw.shear[k] = pre[k];
  const ContactForcePass rr = hertz_history_force_pass(raw, p);
  EXPECT_TRUE(rr.sliding);
  expect_rel(std::hypot(rr.f_t[0], rr.f_t[2]), cap, "capped |f_t|");
}

TEST(HertzHistoryContact, SpinEntersTheContactPointVelocity) {
  ContactInput in;
  in.delta[1] = 1.99;  // en = +y, overlap 0.01
  in.radi = 1.2;
  in.radj = 0.8;
  in.mi = 3.0;
  in.mj = 1.0;
  in.v_i[0] = 0.1;   // translational slip
  in.v_i[1] = -0.2;  // normal part, must not enter vt
  in.omega_i[2] = 2.0;
  in.omega_j[2] = 3.0;
  in.omega_i[1] = 5.0;  // spin about the normal: no contact-point slip
  const ContactForcePass r = hertz_history_force_pass(in, params());
  // i's contact point sits at -cri en, j's at +crj en; w x (-cri y^) for w = wz z^
  // is +cri wz x^, and -(w_j x crj y^) = +crj wzj x^.
  const double cri = 1.2 - 0.005, crj = 0.8 - 0.005;
  expect_rel(r.vtr[0], 0.1 + cri * 2.0 + crj * 3.0, "vt x");
  EXPECT_NEAR(r.vtr[1], 0.0, 1e-15);
  EXPECT_NEAR(r.vtr[2], 0.0, 1e-15);
  expect_rel(r.vn, -0.2, "vn");
  // meff = 3/4 and reff = 0.48 in the normal damping.
  expect_rel(r.gamman, std::sqrt(0.48 * 0.01) * 0.75 * params().gamma_n, "gamman");
}

TEST(HertzHistoryContact, SwappingIAndJFlipsForceKeepsRates) {
  ContactInput a;
  a.delta[0] = 0.7;
  a.delta[1] = 1.5;
  a.delta[2] = -0.9;  // |delta| = 1.8795, overlap ~0.12
  a.radi = 1.1;
  a.radj = 0.9;
  a.mi = 1.7;
  a.mj = 0.6;
  const double vi[3] = {0.3, -0.1, 0.2}, vj[3] = {-0.2, 0.4, 0.1};
  const double wi[3] = {1.0, 0.5, -2.0}, wj[3] = {-0.3, 0.8, 0.6};
  for (int k = 0; k < 3; ++k) {
    a.v_i[k] = vi[k];
    a.v_j[k] = vj[k];
    a.omega_i[k] = wi[k];
    a.omega_j[k] = wj[k];
  }
  for (double scale : {1e-4, 1.0}) {  // sticking, then sliding (over the cap)
    const double sh[3] = {0.2 * scale, 0.1 * scale, 0.3 * scale};  // any; projected or not
    for (int k = 0; k < 3; ++k) a.shear[k] = sh[k];
    ContactInput b;
    b.radi = a.radj;
    b.radj = a.radi;
    b.mi = a.mj;
    b.mj = a.mi;
    for (int k = 0; k < 3; ++k) {
      b.delta[k] = -a.delta[k];
      b.v_i[k] = a.v_j[k];
      b.v_j[k] = a.v_i[k];
      b.omega_i[k] = a.omega_j[k];
      b.omega_j[k] = a.omega_i[k];
      b.shear[k] = -a.shear[k];  // history of (j,i) is minus that of (i,j)
    }
    const ContactLaw p = params();
    const ContactForcePass ca = hertz_history_force_pass(a, p);
    const ContactForcePass cb = hertz_history_force_pass(b, p);
    const ContactRates ra = rates_at_force_pass(a, ca);
    const ContactRates rb = rates_at_force_pass(b, cb);
    ASSERT_TRUE(ca.in_contact);
    EXPECT_EQ(ca.sliding, scale == 1.0);
    EXPECT_EQ(cb.sliding, ca.sliding);
    const Force fa = total(ca), fb = total(cb);
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(fb.f[k], -fa.f[k]);
      EXPECT_DOUBLE_EQ(cb.vtr[k], -ca.vtr[k]);
    }
    EXPECT_DOUBLE_EQ(cb.vn, ca.vn);
    EXPECT_DOUBLE_EQ(rb.gamma_n, ra.gamma_n);
    EXPECT_DOUBLE_EQ(rb.gamma_s_paper, ra.gamma_s_paper);
    EXPECT_DOUBLE_EQ(rb.gamma_s_actual, ra.gamma_s_actual);
    EXPECT_DOUBLE_EQ(rb.gamma_t_damp, ra.gamma_t_damp);
  }
}

TEST(HertzHistoryContact, NktvConversionDividesStiffnessOnly) {
  ContactInput in = pair_along(0);
  in.v_i[0] = -1.0;
  ContactLaw p = params();
  const ContactForcePass r1 = hertz_history_force_pass(in, p);
  p.nktv2p = 4.0;
  const ContactForcePass r4 = hertz_history_force_pass(in, p);
  expect_rel(r4.kn, r1.kn / 4.0, "kn");
  expect_rel(r4.kt, r1.kt / 4.0, "kt");
  EXPECT_DOUBLE_EQ(r4.gamman, r1.gamman);
}
