// Full-step contact rates: with unchanged velocities they equal the force-pass
// rates of the kernel; a sliding contact by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_power.h"

using namespace friction;

namespace {
HertzContactInput sliding_pair() {
  HertzContactInput in;
  in.delta[0] = 0.00099;  // 10 um overlap of two 1 mm grains along x
  in.radi = in.radj = 0.0005;
  in.mi = in.mj = 1.3e-6;
  in.v_i[0] = -0.1;
  in.v_i[1] = 0.3;
  in.omega_j[2] = 50.0;
  in.shear[1] = 1e-3;  // far beyond the cap: slides
  return in;
}
HertzHistoryParams params() {
  HertzHistoryParams p;
  p.k_n = 1e9;
  p.k_t = 5e8;
  p.gamma_n = 3e8;
  p.gamma_t = 1e8;
  p.mu = 0.3;
  return p;
}
}  // namespace

TEST(ContactPower, SameVelocitiesGiveTheForcePassRates) {
  for (double shear_y : {1e-3, 1e-9}) {  // sliding, sticking (with tangential damping)
    HertzContactInput in = sliding_pair();
    in.shear[1] = shear_y;
    const HertzContactResult c = evaluate_hertz_history_contact(in, params());
    const ContactRates r = contact_rates(contact_forces(in, hertz_history_force_pass(in, params())), in.v_i, in.v_j, in.omega_i, in.omega_j);
    EXPECT_NEAR(r.gamma_n, c.gamma_n, 1e-12 * std::fabs(c.gamma_n));
    EXPECT_NEAR(r.gamma_s_actual, c.gamma_s_actual, 1e-12 * std::fabs(c.gamma_s_actual) + 1e-300);
    EXPECT_NEAR(r.gamma_s_paper, c.gamma_s_paper, 1e-12 * std::fabs(c.gamma_s_paper) + 1e-300);
    EXPECT_NEAR(r.gamma_t_damp, c.gamma_t_damp, 1e-12 * std::fabs(c.gamma_t_damp) + 1e-300);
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
