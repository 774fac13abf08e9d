// Full-step contact rates: at the force pass's own velocities against the
// closed forms of a sliding and a sticking pair; a sliding contact by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_power.h"

using namespace friction;

namespace {
ContactInput sliding_pair() {
  ContactInput in;
  in.delta[0] = 0.00099;  // 10 um overlap of two 1 mm grains along x
  in.radi = in.radj = 0.0005;
  in.mi = in.mj = 1.3e-6;
  in.v_i[0] = -0.1;
  in.v_i[1] = 0.3;
  in.omega_j[2] = 50.0;
  in.shear[1] = 1e-3;  // far beyond the cap: slides
  return in;
}
ContactLaw params() {
  ContactLaw p;
  p.k_n = 1e9;
  p.k_t = 5e8;
  p.gamma_n = 3e8;
  p.gamma_t = 1e8;
  p.mu = 0.3;
  return p;
}
}  // namespace

TEST(ContactPower, SameVelocitiesGiveTheForcePassRates) {
  // The pair by hand: overlap 1e-5 along en = +x, vr = (-0.1, 0.3, 0), vn = -0.1;
  // j spins about z: the contact point's slip is vr_y - crj omega_z, crj = r - overlap/2.
  const double overlap = 1e-5, reff = 0.25e-3, meff = 0.65e-6, vn = -0.1;
  const double vt = 0.3 - (0.5e-3 - 0.5 * overlap) * 50.0;  // 0.27525 along +y
  const double pk = std::sqrt(reff * overlap);                // polyhertz
  const double kt = pk * params().k_t, gamman = pk * meff * params().gamma_n, gammat = pk * meff * params().gamma_t;
  const double fn = pk * params().k_n * overlap - gamman * vn;
  for (double shear_y : {1e-3, 1e-9}) {  // sliding, sticking (with tangential damping)
    ContactInput in = sliding_pair();
    in.shear[1] = shear_y;
    const bool sliding = kt * shear_y > params().mu * fn;
    EXPECT_EQ(sliding, shear_y == 1e-3);
    const ContactForcePass c = hertz_history_force_pass(in, params());
    const ContactRates r = contact_rates(contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
    // gamman vn^2; sliding: F_t = -mu fn y^ (capped), so -F_t . v_t = |F_t| |v_t| = mu fn vt;
    // sticking: F_t^damp = -gammat vt y^, -F_t^damp . v_t = gammat vt^2, and the
    // spring's -(-kt shear) . v_t = kt shear_y vt.
    const double gamma_n = gamman * vn * vn;
    const double gamma_s = sliding ? params().mu * fn * vt : 0.0;
    const double gamma_t_damp = sliding ? 0.0 : gammat * vt * vt;
    const double spring = sliding ? 0.0 : kt * shear_y * vt;
    EXPECT_NEAR(r.gamma_n, gamma_n, 1e-12 * std::fabs(gamma_n));
    EXPECT_NEAR(r.gamma_s_actual, gamma_s, 1e-12 * std::fabs(gamma_s) + 1e-300);
    EXPECT_NEAR(r.gamma_s_paper, gamma_s, 1e-12 * std::fabs(gamma_s) + 1e-300);
    EXPECT_NEAR(r.gamma_t_damp, gamma_t_damp, 1e-12 * std::fabs(gamma_t_damp) + 1e-300);
    EXPECT_NEAR(r.sticking_spring_power, spring, 1e-12 * std::fabs(spring) + 1e-300);
    // rates_at_force_pass is this same call
    const ContactRates q = rates_at_force_pass(in, c);
    EXPECT_EQ(q.gamma_n, r.gamma_n);
    EXPECT_EQ(q.gamma_s_actual, r.gamma_s_actual);
    EXPECT_EQ(q.gamma_s_paper, r.gamma_s_paper);
    EXPECT_EQ(q.gamma_t_damp, r.gamma_t_damp);
    EXPECT_EQ(q.sticking_spring_power, r.sticking_spring_power);
  }
}

TEST(ContactPower, SlidingByHand) {
  ContactForces f;
  f.en[0] = 1.0;
  f.fn_viscous = 2.0;  // along +x
  f.f_t[1] = -3.0;
  f.cri = f.crj = 0.5;
  f.sliding = true;
  const double vi[3] = {-0.5, 1.0, 0.0}, vj[3] = {0, 0, 0}, wi[3] = {0, 0, 0}, wj[3] = {0, 0, 4.0};
  // vn = -0.5; vt = (0, 1, 0) - (0.5*4 z) x x = (0, 1, 0) - (0, 2, 0) = (0, -1, 0)
  const ContactRates r = contact_rates(f, vi, vj, wi, wj);
  EXPECT_DOUBLE_EQ(r.gamma_n, 1.0);          // -2 * -0.5
  EXPECT_DOUBLE_EQ(r.gamma_s_actual, -3.0);  // -(-3 * -1): friction along the slip here does work
  EXPECT_DOUBLE_EQ(r.gamma_s_paper, 3.0);
  EXPECT_DOUBLE_EQ(r.gamma_t_damp, 0.0);
}
