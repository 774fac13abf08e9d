// The LAMMPS gran/hertz/history kernel (lammps_hertz_history.h) and its rates
// against closed forms written here: F_n = sqrt(R_eff delta) (kn delta -
// meff gamman v_n), F_t = -sqrt(R_eff delta) (kt xi + meff gammat v_t) with
// Coulomb on the sum, spin with the full radius as lever arm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/arg_error.h"
#include "core/lammps_hertz_history.h"

using friction::ContactRates;
using friction::ContactInput;
using friction::ContactForcePass;
using friction::LammpsHertzHistoryParams;
using friction::lammps_contact_forces;
using friction::lammps_hertz_history_force_pass;
using friction::lammps_rates_at_force_pass;

namespace {

LammpsHertzHistoryParams coefficients(bool damping) {
  LammpsHertzHistoryParams p;
  p.kn = 2e5;
  p.kt = 2e5 * 2.0 / 7.0;
  p.gamman = 20.0;
  p.gammat = damping ? 10.0 : 0.0;
  p.dampflag = damping ? 1 : 0;
  p.xmu = 0.4;
  return p;
}

// Spheres of radius 1 and mass 2 (meff 1), i above j (en = +y), 0.02 overlap:
// polyhertz = sqrt(0.02 * 1 * 1 / 2) = 0.1.
ContactInput stacked() {
  ContactInput in;
  in.delta[1] = 1.98;
  in.radi = in.radj = 1.0;
  in.mi = in.mj = 2.0;
  return in;
}
constexpr double kPoly = 0.1, kOverlap = 0.02;

void near_rel(double got, double want, const char* what, double rel = 1e-12) {
  EXPECT_NEAR(got, want, rel * std::fabs(want) + 1e-300) << what;
}

}  // namespace

TEST(LammpsHertzHistory, TouchingExactlyIsNoContact) {
  ContactInput in = stacked();
  in.delta[1] = 2.0;
  EXPECT_FALSE(lammps_hertz_history_force_pass(in, coefficients(true)).in_contact);
  in.delta[1] = 1.9999;
  EXPECT_TRUE(lammps_hertz_history_force_pass(in, coefficients(true)).in_contact);
}

TEST(LammpsHertzHistory, NormalForceOfApproachingPair) {
  ContactInput in = stacked();
  in.v_i[1] = -0.3;  // i comes down onto j at 0.3 + 0.2
  in.v_j[1] = 0.2;
  const LammpsHertzHistoryParams p = coefficients(true);
  const ContactForcePass c = lammps_hertz_history_force_pass(in, p);
  const ContactRates r = lammps_rates_at_force_pass(in, c);
  ASSERT_TRUE(c.in_contact);
  const double elastic = kPoly * p.kn * kOverlap;       // 400
  const double viscous = kPoly * 1.0 * p.gamman * 0.5;  // meff 1, |vn| 0.5: 1
  near_rel(c.deltan, kOverlap, "overlap");
  near_rel(c.vn, -0.5, "vn");
  near_rel(c.fn_elastic, elastic, "elastic");
  near_rel(c.fn_viscous, viscous, "viscous");
  near_rel(c.fn, elastic + viscous, "fn");
  near_rel(c.en[1], 1.0, "en");
  near_rel(r.gamma_n, viscous * 0.5, "Gamma_n");
  EXPECT_FALSE(c.sliding);
  EXPECT_EQ(r.gamma_s_actual, 0.0);
  near_rel(friction::hertz_elastic_energy(c), 0.4 * elastic * kOverlap, "U_n");
}

TEST(LammpsHertzHistory, LimitDampingClipsTheAttraction) {
  ContactInput in = stacked();
  in.v_i[1] = 300.0;  // separating fast: the damping would pull
  LammpsHertzHistoryParams p = coefficients(false);
  const double elastic = kPoly * p.kn * kOverlap, viscous = kPoly * p.gamman * 300.0;
  ContactForcePass c = lammps_hertz_history_force_pass(in, p);
  near_rel(c.fn, elastic - viscous, "attractive");
  EXPECT_FALSE(c.force_limited);
  p.limit_damping = true;
  c = lammps_hertz_history_force_pass(in, p);
  EXPECT_TRUE(c.force_limited);
  EXPECT_EQ(c.fn, 0.0);
  near_rel(c.fn_viscous, -elastic, "non-elastic part");
  near_rel(lammps_rates_at_force_pass(in, c).gamma_n, elastic * 300.0, "released elastic power");
}

TEST(LammpsHertzHistory, StickingSpringAndDamping) {
  ContactInput in = stacked();
  in.v_i[2] = 0.05;
  in.shear[2] = 2e-4;
  for (bool damping : {true, false}) {
    const LammpsHertzHistoryParams p = coefficients(damping);
    const ContactForcePass c = lammps_hertz_history_force_pass(in, p);
    const ContactRates r = lammps_rates_at_force_pass(in, c);
    const double spring = kPoly * p.kt * 2e-4, damp = kPoly * p.gammat * 0.05;
    ASSERT_LT(spring + damp, p.xmu * kPoly * p.kn * kOverlap);
    EXPECT_FALSE(c.sliding);
    near_rel(c.f_t[2], -(spring + damp), "f_t");
    EXPECT_EQ(c.f_t[0], 0.0);
    near_rel(c.kt, kPoly * p.kt, "kt");
    near_rel(c.gammat, kPoly * p.gammat, "gammat");
    near_rel(r.gamma_t_damp, damp * 0.05, "Gamma_t", 1e-9);
    near_rel(r.sticking_spring_power, spring * 0.05, "spring power", 1e-9);
    EXPECT_EQ(r.gamma_s_actual, 0.0);
  }
}

TEST(LammpsHertzHistory, DampingCountsTowardsTheCoulombCap) {
  // The spring alone is inside the cone, spring + damping is not: LAMMPS slides
  // (LIGGGHTS would stick and add the damping).
  ContactInput in = stacked();
  const LammpsHertzHistoryParams p = coefficients(true);
  const double cap = p.xmu * kPoly * p.kn * kOverlap;  // 160
  in.v_i[0] = 0.6 * cap / (kPoly * p.gammat);           // damping alone 0.6 cap, along x
  in.shear[2] = 0.9 * cap / (kPoly * p.kt);             // spring alone 0.9 cap, along z
  // LAMMPS' rescale stores xi' = (cap/|F|)(xi + meff gammat vtr/kt) - meff gammat vtr/kt
  const double spring[3] = {0.0, 0.0, -0.9 * cap}, damping[3] = {-0.6 * cap, 0.0, 0.0};
  const double mag = std::sqrt(0.81 + 0.36) * cap;
  ASSERT_GT(mag, cap);
  const double a = p.gammat * in.v_i[0] / p.kt;  // meff 1
  ContactInput stored = in;
  stored.shear[0] = (cap / mag) * (0.0 + a) - a;
  stored.shear[2] = (cap / mag) * in.shear[2];
  const ContactForcePass c = lammps_hertz_history_force_pass(stored, p);
  const ContactRates r = lammps_rates_at_force_pass(stored, c);
  EXPECT_TRUE(c.sliding);
  // the capped force points along spring + damping
  near_rel(c.f_t[0], (spring[0] + damping[0]) * cap / mag, "f_t x", 1e-10);
  near_rel(c.f_t[2], (spring[2] + damping[2]) * cap / mag, "f_t z", 1e-10);
  near_rel(r.gamma_s_actual, -c.f_t[0] * in.v_i[0], "Gamma_s = -F_t.v_t", 1e-10);
  near_rel(r.gamma_s_paper, cap * in.v_i[0], "|F_t||v_t|", 1e-10);
  EXPECT_EQ(r.gamma_t_damp, 0.0);
  // the history as it was before the rescale is capped the same way (setup pass)
  const ContactForcePass raw = lammps_hertz_history_force_pass(in, p);
  EXPECT_TRUE(raw.sliding);
  near_rel(raw.f_t[0], c.f_t[0], "raw x", 1e-10);
  near_rel(raw.f_t[2], c.f_t[2], "raw z", 1e-10);
  // a contact just inside the cap sticks
  ContactInput inside = stored;
  for (double& s : inside.shear) s *= 0.5;
  EXPECT_FALSE(lammps_hertz_history_force_pass(inside, p).sliding);
}

TEST(LammpsHertzHistory, ZeroHistoryOverTheCapHasNoTangentialForce) {
  ContactInput in = stacked();
  const LammpsHertzHistoryParams p = coefficients(true);
  in.v_i[0] = 10.0 * p.xmu * p.kn * kOverlap / p.gammat;  // damping alone 10x the cap
  const ContactForcePass c = lammps_hertz_history_force_pass(in, p);
  EXPECT_TRUE(c.sliding);
  EXPECT_EQ(c.f_t[0], 0.0);
  EXPECT_EQ(c.f_t[2], 0.0);
}

TEST(LammpsHertzHistory, SpinLeverArmIsTheFullRadius) {
  ContactInput in;
  in.delta[1] = 1.9;  // overlap 0.1
  in.radi = 1.2;
  in.radj = 0.8;
  in.mi = 3.0;
  in.mj = 1.0;
  in.omega_i[2] = 2.0;
  in.omega_j[2] = -1.0;
  in.v_i[0] = 0.25;
  const ContactForcePass c = lammps_hertz_history_force_pass(in, coefficients(true));
  // vt - (rad_i w_i + rad_j w_j) x en, en = +y: (wz z^) x y^ = -wz x^
  near_rel(c.vtr[0], 0.25 + 1.2 * 2.0 + 0.8 * -1.0, "vtr x");
  EXPECT_NEAR(c.vtr[2], 0.0, 1e-15);
  near_rel(c.gamman, std::sqrt(0.1 * 1.2 * 0.8 / 2.0) * 0.75 * 20.0, "polyhertz meff gamman");
  const friction::ContactForces f = lammps_contact_forces(in, c);
  EXPECT_EQ(f.cri, 1.2);
  EXPECT_EQ(f.crj, 0.8);
  // the full-step rates use the same lever arms: at the force pass's own spins
  // the contact-point velocity is vtr, so Gamma_t = -F_t^damp . vtr
  const ContactRates r = lammps_rates_at_force_pass(in, c);
  near_rel(r.gamma_t_damp, c.gammat * c.vtr[0] * c.vtr[0], "Gamma_t", 1e-9);
}

TEST(LammpsHertzHistory, RestartSettingsRecord) {
  unsigned char bytes[friction::kLammpsRestartSettingsSize];
  const double d[5] = {1e7, 3e6, 50.0, 0.0, 0.5};
  const int dampflag = 0;
  std::memcpy(bytes, d, sizeof d);
  std::memcpy(bytes + sizeof d, &dampflag, sizeof dampflag);
  const LammpsHertzHistoryParams p = friction::lammps_params_from_restart_settings(bytes, sizeof bytes);
  EXPECT_EQ(p.kn, 1e7);
  EXPECT_EQ(p.kt, 3e6);
  EXPECT_EQ(p.gamman, 50.0);
  EXPECT_EQ(p.xmu, 0.5);
  EXPECT_EQ(p.dampflag, 0);
  EXPECT_FALSE(p.tangential_damping());
  EXPECT_THROW(friction::lammps_params_from_restart_settings(bytes, sizeof bytes - 1), friction::ArgError);
}
