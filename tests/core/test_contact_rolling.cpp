// The rolling-resistance models (contact_rolling.h) and their place in the
// contact's torques and rates (contact_power.h), against closed forms: the
// cdt torque's size and direction, epsd2's cap, the split of the rolling
// power into dissipation and spring work, and the conservation of angular
// momentum by a contact's torques.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace friction;

namespace {
double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const double a[3]) { return std::sqrt(dot(a, a)); }

// Two 1 mm grains 10 um into each other along x, spinning apart about y and z.
ContactInput spinning_pair() {
  ContactInput in;
  in.delta[0] = 0.00099;
  in.radi = in.radj = 0.0005;
  in.mi = in.mj = 1.3e-6;
  in.omega_i[1] = 30.0;
  in.omega_i[2] = -10.0;
  in.omega_j[0] = 5.0;  // about the normal: torsion
  in.omega_j[2] = 20.0;
  return in;
}
ContactLaw law(RollingLaw rolling) {
  ContactLaw p;
  p.k_n = 1e9;
  p.k_t = 5e8;
  p.gamma_n = 3e8;
  p.gamma_t = 1e8;
  p.mu = 0.3;
  p.rolling = rolling;
  p.mu_r = 0.1;
  return p;
}
}  // namespace

TEST(RollingModels, Names) {
  for (RollingLaw l : {RollingLaw::kOff, RollingLaw::kCdt, RollingLaw::kEpsd2, RollingLaw::kEpsd, RollingLaw::kEpsd3}) {
    RollingLaw back = RollingLaw::kOff;
    ASSERT_TRUE(rolling_law_from_name(rolling_law_name(l), &back));
    EXPECT_EQ(back, l);
  }
  RollingLaw none;
  EXPECT_FALSE(rolling_law_from_name("luding", &none));  // not modelled: refused by name
  EXPECT_EQ(rolling_history_values(RollingLaw::kEpsd2), 3);
  EXPECT_EQ(rolling_history_values(RollingLaw::kEpsd), 3);
  EXPECT_EQ(rolling_history_values(RollingLaw::kEpsd3), 3);
  EXPECT_EQ(rolling_history_values(RollingLaw::kCdt), 0);
}

TEST(RollingModels, CdtOpposesTheRelativeSpinWithMuRFnReff) {
  const ContactInput in = spinning_pair();
  const ContactForcePass c = contact_force_pass(in, law(RollingLaw::kCdt));
  ASSERT_TRUE(c.in_contact);
  // w_i - w_j = (-5, 30, -30); en = +x: the torsion part (-5 about x) is removed
  const double reff = 0.25e-3, fn_el = c.kn * c.deltan;
  const double w[3] = {-5.0, 30.0, -30.0}, w_t[3] = {0.0, 30.0, -30.0};
  const double size = 0.1 * fn_el * reff;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.roll.t[k], size * w[k] / norm(w) * (k == 0 ? 0.0 : 1.0), 1e-15 * size);
  EXPECT_TRUE(c.roll.at_limit);
  EXPECT_EQ(c.roll.kr, 0.0);
  // its power is mu_r F_el reff |w_t|^2 / |w| >= 0: dissipated, all of it
  const ContactRates r = rates_at_force_pass(in, c);
  EXPECT_NEAR(r.gamma_r, size * dot(w_t, w_t) / norm(w), 1e-13 * r.gamma_r);
  EXPECT_EQ(r.roll_spring_power, 0.0);
  // torsionTorque on: the whole relative spin
  ContactLaw torsion = law(RollingLaw::kCdt);
  torsion.torsion_torque = true;
  const ContactForcePass ct = contact_force_pass(in, torsion);
  EXPECT_NEAR(ct.roll.t[0], size * w[0] / norm(w), 1e-15 * size);
  // no relative spin: no torque
  ContactInput still = in;
  for (int k = 0; k < 3; ++k) still.omega_i[k] = still.omega_j[k] = 7.0;
  EXPECT_EQ(norm(contact_force_pass(still, law(RollingLaw::kCdt)).roll.t), 0.0);
}

TEST(RollingModels, Epsd2IsItsStoredTorqueCappedAtMuRFnReff) {
  ContactInput in = spinning_pair();
  const ContactLaw p = law(RollingLaw::kEpsd2);
  const ContactForcePass free = contact_force_pass(in, p);
  const double reff = 0.25e-3, t_max = 0.1 * std::fabs(free.fn) * reff;
  // below the cap: the stored torque itself, a spring of stiffness kt reff^2
  in.roll_history[1] = 0.3 * t_max;
  in.roll_history[2] = -0.4 * t_max;
  ContactForcePass c = contact_force_pass(in, p);
  EXPECT_EQ(c.roll.t[1], in.roll_history[1]);
  EXPECT_EQ(c.roll.t[2], in.roll_history[2]);
  EXPECT_FALSE(c.roll.at_limit);
  EXPECT_DOUBLE_EQ(c.roll.kr, c.kt * reff * reff);
  EXPECT_DOUBLE_EQ(rolling_spring_energy(c.roll), 0.25 * t_max * t_max / (2 * c.kt * reff * reff));
  ContactRates r = rates_at_force_pass(in, c);
  const double w[3] = {-5.0, 30.0, -30.0};
  EXPECT_DOUBLE_EQ(r.roll_spring_power, dot(c.roll.t, w));
  EXPECT_EQ(r.gamma_r, 0.0);
  // at the cap (as LIGGGHTS stores it after a rescale): at the limit, all dissipated
  in.roll_history[1] = 0.6 * t_max;
  in.roll_history[2] = -0.8 * t_max;
  c = contact_force_pass(in, p);
  EXPECT_TRUE(c.roll.at_limit);
  r = rates_at_force_pass(in, c);
  EXPECT_DOUBLE_EQ(r.gamma_r, dot(c.roll.t, w));
  EXPECT_EQ(r.roll_spring_power, 0.0);
  // beyond it (a history not updated this step): capped again
  in.roll_history[1] = 6 * t_max;
  in.roll_history[2] = -8 * t_max;
  c = contact_force_pass(in, p);
  EXPECT_NEAR(norm(c.roll.t), t_max, 1e-15 * t_max);
}

TEST(RollingModels, EpsdIsItsSpringPlusADashpotBelowTheCap) {
  // epsd: kr = 2.25 kn mu_r^2 reff^2, the dashpot visc 2 sqrt(I_r kr) w_t with
  // I_r = 1.4 (m r^2)(m r^2) / (2 m r^2), w_t the relative spin without its
  // part along en; epsd3 the same with its own stiffness factor
  ContactInput in = spinning_pair();
  for (RollingLaw rl : {RollingLaw::kEpsd, RollingLaw::kEpsd3}) {
    ContactLaw p = law(rl);
    p.roll_visc = 0.4;
    p.roll_stiffness = 1.7;
    const ContactForcePass free = contact_force_pass(in, p);
    const double reff = 0.25e-3, t_max = 0.1 * std::fabs(free.fn) * reff;
    const double kr = (rl == RollingLaw::kEpsd ? 2.25 : 1.7) * free.kn * 0.1 * 0.1 * reff * reff;
    const double mr2 = 1.3e-6 * 0.0005 * 0.0005, inertia = 1.4 * mr2 * mr2 / (2 * mr2);
    const double r_coef = 0.4 * 2 * std::sqrt(inertia * kr);
    in.roll_history[1] = 0.3 * t_max;
    in.roll_history[2] = -0.4 * t_max;
    ContactForcePass c = contact_force_pass(in, p);
    EXPECT_FALSE(c.roll.at_limit);
    EXPECT_NEAR(c.roll.kr, kr, 1e-15 * kr);
    const double w_t[3] = {0.0, 30.0, -30.0};  // w_i - w_j = (-5, 30, -30) without its x (normal) part
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(c.roll.t_damp[k], r_coef * w_t[k], 1e-14 * r_coef * 30.0) << k;
      EXPECT_NEAR(c.roll.t[k], in.roll_history[k] + r_coef * w_t[k], 1e-14 * (t_max + r_coef * 30.0)) << k;
    }
    ContactRates r = rates_at_force_pass(in, c);
    const double w[3] = {-5.0, 30.0, -30.0};
    EXPECT_NEAR(r.gamma_r_visc, r_coef * (30.0 * 30.0 + 30.0 * 30.0), 1e-13 * r.gamma_r_visc);  // >= 0
    EXPECT_NEAR(r.roll_spring_power, in.roll_history[1] * w[1] + in.roll_history[2] * w[2],
                1e-13 * t_max * 60.0);
    EXPECT_EQ(r.gamma_r, 0.0);
    EXPECT_NEAR(rolling_spring_energy(c.roll), 0.25 * t_max * t_max / (2 * kr), 1e-14 * t_max * t_max / kr);
    // at the cap: the spring alone, all dissipated
    in.roll_history[1] = 0.6 * t_max;
    in.roll_history[2] = -0.8 * t_max;
    c = contact_force_pass(in, p);
    EXPECT_TRUE(c.roll.at_limit);
    EXPECT_EQ(c.roll.t_damp[1], 0.0);
    r = rates_at_force_pass(in, c);
    EXPECT_EQ(r.gamma_r_visc, 0.0);
    EXPECT_DOUBLE_EQ(r.gamma_r, dot(c.roll.t, w));
    in.roll_history[1] = in.roll_history[2] = 0.0;
  }
}

TEST(RollingModels, ContactTorquesConserveAngularMomentum) {
  // About the origin: x_i x F + x_j x (-F) + torque_i + torque_j = 0 for the
  // tangential force (levers cri + crj = r) and the rolling torque (-t + t).
  for (RollingLaw rl : {RollingLaw::kOff, RollingLaw::kCdt, RollingLaw::kEpsd2, RollingLaw::kEpsd}) {
    ContactInput in = spinning_pair();
    in.delta[0] = 0.00097;  // an oblique contact, 9.6 um overlap
    in.delta[1] = 0.0002;
    in.v_i[2] = 0.2;
    in.shear[2] = 1e-7;
    in.roll_history[1] = 1e-9;
    const ContactForcePass c = contact_force_pass(in, law(rl));
    ASSERT_TRUE(c.in_contact);
    const ContactForces f = contact_forces(in, c);
    double ti[3], tj[3], force[3];
    contact_torques(f, ti, tj);
    total_force(c, force);
    const double* d = in.delta;  // x_i - x_j, x_j at the origin
    const double lever[3] = {d[1] * force[2] - d[2] * force[1], d[2] * force[0] - d[0] * force[2],
                             d[0] * force[1] - d[1] * force[0]};
    const double scale = norm(d) * norm(force);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(lever[k] + ti[k] + tj[k], 0.0, 1e-14 * scale) << rolling_law_name(rl);
    if (rl != RollingLaw::kOff) EXPECT_GT(norm(c.roll.t), 0.0);
  }
}

TEST(RollingModels, AWallSeesTheSurfaceModelsSpinButTakesPowerFromTheGrainsOwn) {
  WallContactInput in;
  in.radi = 0.0005;
  in.mi = 1.3e-6;
  in.overlap = 1e-5;
  in.delta[2] = in.radi - in.overlap;  // the grain above a floor
  in.omega_i[0] = 40.0;
  ContactLaw p = law(RollingLaw::kCdt);
  const ContactForcePass c = wall_contact_kernel(p)(in, p, kSlidingEps);
  ASSERT_TRUE(c.in_contact);
  // reff = radi, F_el = kn overlap, along the spin (the surface model's wr is parallel to w_i)
  EXPECT_NEAR(c.roll.t[0], 0.1 * c.kn * c.deltan * in.radi, 1e-15 * std::fabs(c.roll.t[0]));
  const ContactRates r = wall_rates_at_force_pass(in, c);
  EXPECT_NEAR(r.gamma_r, c.roll.t[0] * 40.0, 1e-15 * r.gamma_r);  // t . w_i, not t . wr
}

TEST(RollingModels, NoRollingModelNoTorqueNoRates) {
  ContactInput in = spinning_pair();
  in.roll_history[1] = 1.0;  // ignored without a rolling model
  const ContactForcePass c = contact_force_pass(in, law(RollingLaw::kOff));
  EXPECT_EQ(norm(c.roll.t), 0.0);
  const ContactRates r = rates_at_force_pass(in, c);
  EXPECT_EQ(r.gamma_r, 0.0);
  EXPECT_EQ(r.roll_spring_power, 0.0);
}
