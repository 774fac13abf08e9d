// The LAMMPS gran/hertz/history kernel (lammps_gran_classic.h) and its rates
// against closed forms written here: F_n = sqrt(R_eff delta) (kn delta -
// meff gamman v_n), F_t = -sqrt(R_eff delta) (kt xi + meff gammat v_t) with
// Coulomb on the sum, spin with the full radius as lever arm.
#include <gtest/gtest.h>

#include <cmath>

#include "core/lammps_gran_classic.h"

using friction::ContactRates;
using friction::ContactInput;
using friction::ContactForcePass;
using friction::LammpsGranParams;
using friction::lammps_contact_forces;
using friction::lammps_gran_force_pass;
using friction::lammps_rates_at_force_pass;

namespace {

LammpsGranParams coefficients(bool damping) {
  LammpsGranParams p;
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
  EXPECT_FALSE(lammps_gran_force_pass(in, coefficients(true)).in_contact);
  in.delta[1] = 1.9999;
  EXPECT_TRUE(lammps_gran_force_pass(in, coefficients(true)).in_contact);
}

TEST(LammpsHertzHistory, NormalForceOfApproachingPair) {
  ContactInput in = stacked();
  in.v_i[1] = -0.3;  // i comes down onto j at 0.3 + 0.2
  in.v_j[1] = 0.2;
  const LammpsGranParams p = coefficients(true);
  const ContactForcePass c = lammps_gran_force_pass(in, p);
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
  LammpsGranParams p = coefficients(false);
  const double elastic = kPoly * p.kn * kOverlap, viscous = kPoly * p.gamman * 300.0;
  ContactForcePass c = lammps_gran_force_pass(in, p);
  near_rel(c.fn, elastic - viscous, "attractive");
  EXPECT_FALSE(c.force_limited);
  p.limit_damping = true;
  c = lammps_gran_force_pass(in, p);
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
    const LammpsGranParams p = coefficients(damping);
    const ContactForcePass c = lammps_gran_force_pass(in, p);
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
  const LammpsGranParams p = coefficients(true);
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
  const ContactForcePass c = lammps_gran_force_pass(stored, p);
  const ContactRates r = lammps_rates_at_force_pass(stored, c);
  EXPECT_TRUE(c.sliding);
  // the capped force points along spring + damping
  near_rel(c.f_t[0], (spring[0] + damping[0]) * cap / mag, "f_t x", 1e-10);
  near_rel(c.f_t[2], (spring[2] + damping[2]) * cap / mag, "f_t z", 1e-10);
  near_rel(r.gamma_s_actual, -c.f_t[0] * in.v_i[0], "Gamma_s = -F_t.v_t", 1e-10);
  near_rel(r.gamma_s_paper, cap * in.v_i[0], "|F_t||v_t|", 1e-10);
  EXPECT_EQ(r.gamma_t_damp, 0.0);
  // the history as it was before the rescale is capped the same way (setup pass)
  const ContactForcePass raw = lammps_gran_force_pass(in, p);
  EXPECT_TRUE(raw.sliding);
  near_rel(raw.f_t[0], c.f_t[0], "raw x", 1e-10);
  near_rel(raw.f_t[2], c.f_t[2], "raw z", 1e-10);
  // a contact just inside the cap sticks
  ContactInput inside = stored;
  for (double& s : inside.shear) s *= 0.5;
  EXPECT_FALSE(lammps_gran_force_pass(inside, p).sliding);
}

TEST(LammpsHertzHistory, ZeroHistoryOverTheCapHasNoTangentialForce) {
  ContactInput in = stacked();
  const LammpsGranParams p = coefficients(true);
  in.v_i[0] = 10.0 * p.xmu * p.kn * kOverlap / p.gammat;  // damping alone 10x the cap
  const ContactForcePass c = lammps_gran_force_pass(in, p);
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
  const ContactForcePass c = lammps_gran_force_pass(in, coefficients(true));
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

// ---- gran/hooke/history and gran/hooke: the same law without the Hertz factor

namespace {
LammpsGranParams hooke(friction::LammpsGranStyle style) {
  LammpsGranParams p = coefficients(true);
  p.style = style;
  p.kn = 2e3;  // [force/length]
  p.kt = 2e3 * 2.0 / 7.0;
  return p;
}
}  // namespace

TEST(LammpsHookeHistory, NormalForceIsLinearInTheOverlap) {
  ContactInput in = stacked();
  in.v_i[1] = -0.3;
  in.v_j[1] = 0.2;
  for (auto style : {friction::LammpsGranStyle::kHookeHistory, friction::LammpsGranStyle::kHooke}) {
    const LammpsGranParams p = hooke(style);
    const ContactForcePass c = lammps_gran_force_pass(in, p);
    const ContactRates r = lammps_rates_at_force_pass(in, c);
    const double elastic = p.kn * kOverlap, viscous = 1.0 * p.gamman * 0.5;  // meff 1, |vn| 0.5
    near_rel(c.fn_elastic, elastic, "elastic");
    near_rel(c.fn_viscous, viscous, "viscous");
    near_rel(c.fn, elastic + viscous, "fn");
    near_rel(r.gamma_n, viscous * 0.5, "Gamma_n");
    near_rel(friction::hooke_elastic_energy(c), 0.5 * p.kn * kOverlap * kOverlap, "U = kn delta^2 / 2");
  }
}

TEST(LammpsHookeHistory, StickingSpringAndDampingWithoutTheHertzFactor) {
  ContactInput in = stacked();
  in.v_i[2] = 0.05;
  in.shear[2] = 2e-4;
  const LammpsGranParams p = hooke(friction::LammpsGranStyle::kHookeHistory);
  const ContactForcePass c = lammps_gran_force_pass(in, p);
  const ContactRates r = lammps_rates_at_force_pass(in, c);
  const double spring = p.kt * 2e-4, damp = p.gammat * 0.05;
  ASSERT_LT(spring + damp, p.xmu * p.kn * kOverlap);
  EXPECT_FALSE(c.sliding);
  near_rel(c.f_t[2], -(spring + damp), "f_t");
  near_rel(r.gamma_t_damp, damp * 0.05, "Gamma_t", 1e-9);
  near_rel(r.sticking_spring_power, spring * 0.05, "spring power", 1e-9);
}

TEST(LammpsHooke, NoHistoryDampingUnderTheCapIsTangentialDamping) {
  ContactInput in = stacked();
  in.v_i[2] = 0.05;
  in.shear[2] = 1.0;  // gran/hooke keeps no history: ignored
  const LammpsGranParams p = hooke(friction::LammpsGranStyle::kHooke);
  const ContactForcePass c = lammps_gran_force_pass(in, p);
  const ContactRates r = lammps_rates_at_force_pass(in, c);
  const double damp = p.gammat * 0.05;  // meff 1
  ASSERT_LT(damp, p.xmu * p.kn * kOverlap);
  EXPECT_FALSE(c.sliding);
  near_rel(c.f_t[2], -damp, "f_t = -meff gammat vt");
  EXPECT_EQ(c.kt, 0.0);
  near_rel(r.gamma_t_damp, damp * 0.05, "Gamma_t");
  EXPECT_EQ(r.sticking_spring_power, 0.0);
  EXPECT_EQ(r.gamma_s_actual, 0.0);
}

TEST(LammpsHooke, NoHistoryDampingOverTheCapSlides) {
  ContactInput in = stacked();
  const LammpsGranParams p = hooke(friction::LammpsGranStyle::kHooke);
  const double cap = p.xmu * p.kn * kOverlap;  // 16
  in.v_i[0] = 3.0 * cap / p.gammat;             // damping 3x the cap
  const ContactForcePass c = lammps_gran_force_pass(in, p);
  const ContactRates r = lammps_rates_at_force_pass(in, c);
  EXPECT_TRUE(c.sliding);
  near_rel(c.f_t[0], -cap, "|F_t| = xmu F_n");
  near_rel(r.gamma_s_actual, cap * in.v_i[0], "Gamma_s");
  EXPECT_EQ(r.gamma_t_damp, 0.0);
}

TEST(LammpsGranClassic, FrozenGrainGivesTheOthersMass) {
  ContactInput in = stacked();
  in.mi = 3.0;
  in.mj = 5.0;
  in.v_i[1] = -0.5;
  const LammpsGranParams p = hooke(friction::LammpsGranStyle::kHookeHistory);
  near_rel(lammps_gran_force_pass(in, p).fn_viscous, 3.0 * 5.0 / 8.0 * p.gamman * 0.5, "meff both free");
  near_rel(lammps_gran_force_pass(in, p, {true, false}).fn_viscous, 5.0 * p.gamman * 0.5, "i frozen: mj");
  near_rel(lammps_gran_force_pass(in, p, {false, true}).fn_viscous, 3.0 * p.gamman * 0.5, "j frozen: mi");
}

TEST(LammpsGranClassic, PairStyleNames) {
  friction::LammpsGranStyle s = friction::LammpsGranStyle::kHooke;
  EXPECT_TRUE(friction::lammps_gran_style_from_pair_style("gran/hertz/history", &s));
  EXPECT_EQ(s, friction::LammpsGranStyle::kHertzHistory);
  EXPECT_TRUE(friction::lammps_gran_style_from_pair_style("gran/hooke/history", &s));
  EXPECT_EQ(s, friction::LammpsGranStyle::kHookeHistory);
  EXPECT_TRUE(friction::lammps_gran_style_from_pair_style("gran/hooke", &s));
  EXPECT_EQ(s, friction::LammpsGranStyle::kHooke);
  EXPECT_FALSE(friction::lammps_gran_style_from_pair_style("granular", &s));
  EXPECT_EQ(s, friction::LammpsGranStyle::kHooke);
}

// ---- walls (FixWallGran::hooke, hooke_history, hertz_history)

namespace {
// a grain of radius 1, mass 2 resting 0.02 into a floor below it (delta +y)
friction::WallContactInput on_floor() {
  friction::WallContactInput in;
  in.delta[1] = 0.98;
  in.overlap = 0.02;
  in.radi = 1.0;
  in.mi = 2.0;
  return in;
}
}  // namespace

TEST(LammpsWall, HertzFactorOfFlatAndCurvedWalls) {
  friction::WallContactInput in = on_floor();
  in.v_i[1] = -0.5;
  const LammpsGranParams p = coefficients(true);
  const double flat = std::sqrt(0.02 * 1.0);  // sqrt(deltan R)
  ContactForcePass c = friction::lammps_wall_force_pass(in, p, 0.0);
  ASSERT_TRUE(c.in_contact);
  near_rel(c.fn_elastic, flat * p.kn * 0.02, "flat elastic");
  near_rel(c.fn_viscous, flat * 2.0 * p.gamman * 0.5, "flat viscous (meff = the grain's mass)");
  const double rwall = -6.0;  // inside a cylinder of radius 3: LAMMPS' -2 r_c
  c = friction::lammps_wall_force_pass(in, p, rwall);
  const double curved = std::sqrt(0.02 * 1.0 * rwall / (rwall + 1.0));
  near_rel(c.fn_elastic, curved * p.kn * 0.02, "curved elastic");
  // touching exactly is a contact on a wall (rsq <= R^2), with no force
  in.delta[1] = 1.0;
  in.overlap = 0.0;
  c = friction::lammps_wall_force_pass(in, p, 0.0);
  EXPECT_TRUE(c.in_contact);
  EXPECT_EQ(c.fn, 0.0);
  in.delta[1] = 1.0 + 1e-12;
  EXPECT_FALSE(friction::lammps_wall_force_pass(in, p, 0.0).in_contact);
}

TEST(LammpsWall, MovingWallPowerIsWhatTheContactTakes) {
  // A grain at rest on a floor sliding along x under it (hooke/history,
  // sticking, a stored spring): the wall's power goes into the damping and
  // the spring, since the grain gains no kinetic energy.
  friction::WallContactInput in = on_floor();
  in.v_wall[0] = 0.1;
  in.shear[0] = -1e-4;
  const LammpsGranParams p = hooke(friction::LammpsGranStyle::kHookeHistory);
  const ContactForcePass c = friction::lammps_wall_force_pass(in, p, 0.0);
  ASSERT_FALSE(c.sliding);
  const friction::ContactForces f = friction::lammps_wall_contact_forces(in, c);
  EXPECT_EQ(f.cri, 1.0);
  EXPECT_EQ(f.crj, 0.0);
  static const double kNoSpin[3] = {0, 0, 0};
  const ContactRates r = friction::contact_rates(f, in.v_i, in.v_wall, in.omega_i, kNoSpin);
  near_rel(c.f_t[0], -(p.kt * -1e-4 + 2.0 * p.gammat * -0.1), "f_t: spring + damping at vtr = -0.1");
  near_rel(r.gamma_t_damp, 2.0 * p.gammat * 0.01, "Gamma_t = meff gammat v^2");
  const double power_in = friction::wall_power_input(c, in.v_wall);
  near_rel(power_in, r.gamma_t_damp + r.sticking_spring_power, "wall power = damping + spring power", 1e-12);
}
