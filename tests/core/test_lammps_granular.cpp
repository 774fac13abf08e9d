// LAMMPS pair_style granular's kernel (lammps_granular.h) against closed forms
// written here from the LAMMPS documentation of the sub-models: normal
// hooke / hertz / hertz/material / dmt with each damping model, the
// tangential models (displacement and force histories, mindlin's a-scaled
// stiffness, linear_nohistory), rolling sds and twisting marshall / sds, and
// the rates of contact_power.h on their torques.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_power.h"
#include "core/lammps_granular.h"

using friction::ContactForcePass;
using friction::ContactInput;
using friction::ContactRates;
using friction::GranularDamping;
using friction::GranularNormal;
using friction::GranularParams;
using friction::GranularTangential;
using friction::GranularTwist;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Spheres of radius 1 and mass 2 (meff 1), i above j (n = +y), 0.02 overlap:
// Reff = 0.5, a = sqrt(0.02 * 0.5) = 0.1.
ContactInput stacked() {
  ContactInput in;
  in.delta[1] = 1.98;
  in.radi = in.radj = 1.0;
  in.mi = in.mj = 2.0;
  return in;
}
constexpr double kA = 0.1, kOverlap = 0.02, kReff = 0.5;

GranularParams params(GranularNormal normal, GranularDamping damping, GranularTangential tangential) {
  GranularParams p;
  p.normal = normal;
  p.damping = damping;
  p.tangential = tangential;
  p.normal_coeffs[0] = 1e4;  // E
  p.normal_coeffs[1] = 3.0;  // eta_n
  p.tangential_coeffs[0] = 5e3;
  p.tangential_coeffs[1] = 0.5;  // x_gamma_t
  p.tangential_coeffs[2] = 0.4;  // mu_t
  p.tangential_history = tangential != GranularTangential::kLinearNoHistory;
  return p;
}

ContactRates rates(const ContactInput& in, const ContactForcePass& c) {
  return friction::contact_rates(friction::lammps_granular_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
}

void near_rel(double got, double want, const char* what, double rel = 1e-12) {
  EXPECT_NEAR(got, want, rel * std::fabs(want) + 1e-300) << what;
}

}  // namespace

TEST(LammpsGranular, NormalLawsAndDampingModels) {
  ContactInput in = stacked();
  in.v_i[1] = -0.5;  // approaching at 0.5
  struct Case {
    GranularNormal normal;
    GranularDamping damping;
    double elastic, damp_factor;  // Fne and the damping's x (damp = eta_n x)
  };
  const double E = 1e4;
  const Case cases[] = {
      {GranularNormal::kHooke, GranularDamping::kVelocity, E * kOverlap, 1.0},
      {GranularNormal::kHooke, GranularDamping::kMassVelocity, E * kOverlap, 1.0},  // meff 1
      {GranularNormal::kHertz, GranularDamping::kViscoelastic, E * kA * kOverlap, kA * 1.0},
      {GranularNormal::kHertzMaterial, GranularDamping::kTsuji, E * kA * kOverlap, std::sqrt(1.0 * E * kA)},
      {GranularNormal::kHooke, GranularDamping::kTsuji, E * kOverlap, std::sqrt(1.0 * E)}};
  for (const Case& k : cases) {
    const GranularParams p = params(k.normal, k.damping, GranularTangential::kLinearHistory);
    const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
    ASSERT_TRUE(c.in_contact);
    const double viscous = 3.0 * k.damp_factor * 0.5;
    near_rel(c.fn_elastic, k.elastic, "Fne");
    near_rel(c.fn_viscous, viscous, "damping");
    near_rel(c.fn, k.elastic + viscous, "Fn");
    near_rel(rates(in, c).gamma_n, viscous * 0.5, "Gamma_n");
    near_rel(c.hysteresis_energy, (k.normal == GranularNormal::kHooke ? 0.5 : 0.4) * k.elastic * kOverlap,
             "stored energy: kn delta^2/2 or (2/5) E a delta^2");
  }
}

TEST(LammpsGranular, LimitDampingClipsTheAttraction) {
  ContactInput in = stacked();
  in.v_i[1] = 500.0;  // separating fast
  GranularParams p = params(GranularNormal::kHooke, GranularDamping::kVelocity, GranularTangential::kLinearHistory);
  p.limit_damping = true;
  const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
  EXPECT_TRUE(c.force_limited);
  EXPECT_EQ(c.fn, 0.0);
  near_rel(rates(in, c).gamma_n, 1e4 * kOverlap * 500.0, "the released elastic power");
}

TEST(LammpsGranular, DmtAdhesionIsACohesionWithItsPotential) {
  ContactInput in = stacked();
  GranularParams p = params(GranularNormal::kDmt, GranularDamping::kViscoelastic, GranularTangential::kLinearHistory);
  p.normal_coeffs[3] = 2.0;  // coh
  in.shear[0] = 1.0;         // a spring far over the cap: the tangential force is mu_t Fncrit
  const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
  const double adhesion = -4.0 * kPi * 2.0 * kReff;
  near_rel(c.fn_cohesion, adhesion, "-4 pi coh Reff");
  near_rel(c.cohesion_energy, adhesion * kOverlap, "its potential");
  near_rel(c.fn_elastic, 1e4 * kA * kOverlap, "the Hertz part");
  // Fncrit = |Fne + 2 F_pulloff| = |E a delta - 4 pi coh R + 8 pi coh R|
  EXPECT_TRUE(c.sliding);
  near_rel(std::fabs(c.f_t[0]), 0.4 * std::fabs(1e4 * kA * kOverlap + 4.0 * kPi * 2.0 * kReff), "mu_t Fncrit");
}

TEST(LammpsGranular, TangentialHistoriesStickWithTheirDamping) {
  ContactInput in = stacked();
  in.v_i[2] = 0.05;
  const double damp_n = 3.0 * kA * 1.0;  // viscoelastic: eta_n a meff
  const double damp_t = 0.5 * damp_n;
  for (auto model : {GranularTangential::kLinearHistory, GranularTangential::kMindlin,
                     GranularTangential::kMindlinForce, GranularTangential::kMindlinRescaleForce}) {
    const GranularParams p = params(GranularNormal::kHertz, GranularDamping::kViscoelastic, model);
    const bool force = p.force_history();
    in.shear[2] = force ? -0.01 : 2e-6;  // a stored force, or a displacement
    const double kt = p.mindlin() ? 5e3 * kA : 5e3;
    const double spring = force ? in.shear[2] : -kt * in.shear[2];
    const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
    const ContactRates r = rates(in, c);
    ASSERT_FALSE(c.sliding) << friction::granular_tangential_name(model);
    near_rel(c.f_t[2], spring - damp_t * 0.05, friction::granular_tangential_name(model));
    near_rel(r.gamma_t_damp, damp_t * 0.05 * 0.05, "Gamma_t = damp_t v^2", 1e-9);
    near_rel(r.sticking_spring_power, -spring * 0.05, "the spring's work rate", 1e-9);
  }
}

TEST(LammpsGranular, NoHistoryDampingOverTheCapSlides) {
  ContactInput in = stacked();
  const GranularParams p = params(GranularNormal::kHooke, GranularDamping::kVelocity, GranularTangential::kLinearNoHistory);
  const double cap = 0.4 * 1e4 * kOverlap;  // 80
  in.v_i[0] = 100.0;                         // damping 0.5 * 3 * 100 = 150 > cap
  const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
  EXPECT_TRUE(c.sliding);
  near_rel(c.f_t[0], -cap, "|F_t| = mu_t |Fn|");
  near_rel(rates(in, c).gamma_s_actual, cap * 100.0, "Gamma_s");
}

TEST(LammpsGranular, RollingSdsTorqueAndItsRates) {
  ContactInput in = stacked();
  in.omega_i[0] = 2.0;  // relative spin about x; n = +y: vrl = Reff (w x n) = 0.5 * 2 z^
  GranularParams p = params(GranularNormal::kHooke, GranularDamping::kVelocity, GranularTangential::kLinearHistory);
  p.roll = true;
  p.roll_coeffs[0] = 100.0;  // k_r
  p.roll_coeffs[1] = 2.0;    // eta_r
  p.roll_coeffs[2] = 0.1;    // mu_r
  in.roll_history[2] = 1e-3;
  const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
  ASSERT_TRUE(c.has_roll);
  EXPECT_FALSE(c.roll.at_limit);
  const double fr = -100.0 * 1e-3 - 2.0 * 1.0;  // along z
  // torque on i: Reff n x fr = 0.5 (y^ x z^) fr = 0.5 fr x^; RollingTorque's t is minus that
  near_rel(c.roll.t[0], -0.5 * fr, "t");
  const ContactRates r = rates(in, c);
  near_rel(r.gamma_r_visc, 2.0 * 1.0 * 1.0, "the dashpot: eta_r |vrl|^2");
  near_rel(r.roll_spring_power, 100.0 * 1e-3 * 1.0, "the spring's work rate k_r psi . vrl");
  // over the limit: all of -fr . vrl is dissipated
  in.roll_history[2] = 10.0;
  const ContactForcePass s = friction::lammps_granular_force_pass(in, p);
  EXPECT_TRUE(s.roll.at_limit);
  const double frcrit = 0.1 * 1e4 * kOverlap;
  near_rel(rates(in, s).gamma_r, frcrit * 1.0, "Gamma_r = Frcrit |vrl|");
}

TEST(LammpsGranular, TwistingMarshallAndSds) {
  ContactInput in = stacked();
  in.omega_i[1] = 3.0;  // spin about n
  GranularParams p = params(GranularNormal::kHertz, GranularDamping::kViscoelastic, GranularTangential::kMindlin);
  p.twist = GranularTwist::kMarshall;
  in.twist_history = 1e-4;
  const ContactForcePass c = friction::lammps_granular_force_pass(in, p);
  ASSERT_TRUE(c.has_twist);
  const double kt = 5e3 * kA, damp_t = 0.5 * 3.0 * kA;
  const double k_tw = 0.5 * kt * kA * kA, d_tw = 0.5 * damp_t * kA * kA;
  const double m = -k_tw * 1e-4 - d_tw * 3.0;
  ASSERT_LT(std::fabs(m), 2.0 / 3.0 * kA * 0.4 * 1e4 * kA * kOverlap);
  EXPECT_FALSE(c.twist_at_limit);
  near_rel(c.t_twist, m, "Marshall's M");
  const ContactRates r = rates(in, c);
  near_rel(r.gamma_tw_visc, d_tw * 9.0, "the twist dashpot");
  near_rel(r.twist_spring_power, k_tw * 1e-4 * 3.0, "the twist spring's work rate");
  double ti[3], tj[3];
  friction::contact_torques(friction::lammps_granular_forces(in, c), ti, tj);
  near_rel(ti[1], m, "torque M n on i");
  near_rel(tj[1], -m, "and -M n on j");
  // sds over its limit
  p.twist = GranularTwist::kSds;
  p.twist_coeffs[0] = 10.0;
  p.twist_coeffs[1] = 1.0;
  p.twist_coeffs[2] = 1e-3;
  in.twist_history = 100.0;
  const ContactForcePass s = friction::lammps_granular_force_pass(in, p);
  EXPECT_TRUE(s.twist_at_limit);
  const double mtcrit = 1e-3 * 1e4 * kA * kOverlap;
  near_rel(s.t_twist, -mtcrit, "-Mtcrit sign(w)");
  near_rel(rates(in, s).gamma_tw, mtcrit * 3.0, "all of it dissipated");
}

// ---- jkr: the force on its loading curve, its stored energy, pull-off

namespace {
// E (normal_coeffs[0]) = 4/3 E*, as LAMMPS stores the material laws'
GranularParams jkr() {
  GranularParams p = params(GranularNormal::kJkr, GranularDamping::kViscoelastic, GranularTangential::kMindlin);
  p.normal_coeffs[0] = 4.0 / 3.0 * 1e4;  // E* = 1e4
  p.normal_coeffs[1] = 0.0;              // no damping: the energy is the law's alone
  p.normal_coeffs[3] = 5.0;              // coh (work of adhesion)
  return p;
}
// two spheres of radius 1 (Reff 0.5) at overlap delta, touching (the flag)
ContactInput at(double delta) {
  ContactInput in = stacked();
  in.delta[1] = 2.0 - delta;
  in.touch = true;
  return in;
}
}  // namespace

TEST(LammpsGranularJkr, ForceOnTheLoadingCurve) {
  // closed form: for contact radius a, delta = a^2/R - 2 sqrt(pi coh a / E*)
  // and F = 4 E* a^3 / (3 R) - 4 sqrt(pi coh E*) a^3/2
  const GranularParams p = jkr();
  const double estar = 1e4, coh = 5.0, R = kReff;
  for (double a : {0.06, 0.1, 0.15}) {
    const double delta = a * a / R - 2.0 * std::sqrt(kPi * coh * a / estar);
    const ContactForcePass c = friction::lammps_granular_force_pass(at(delta), p);
    ASSERT_TRUE(c.in_contact);
    const double f = 4.0 * estar * a * a * a / (3.0 * R) - 4.0 * std::sqrt(kPi * coh * estar) * std::pow(a, 1.5);
    near_rel(c.fn_elastic, f, "F(a)", 1e-9);
    near_rel(c.fn, f, "no damping: Fn = F(a)", 1e-9);
  }
  // beyond contact (negative overlap) only while the pair's touch flag holds
  ContactInput apart = at(-1e-4);
  EXPECT_TRUE(friction::lammps_granular_force_pass(apart, p).in_contact);
  apart.touch = false;
  EXPECT_FALSE(friction::lammps_granular_force_pass(apart, p).in_contact);
}

TEST(LammpsGranularJkr, StoredEnergyIsTheIntegralOfTheForce) {
  const GranularParams p = jkr();
  const double estar = 1e4, coh = 5.0, R = kReff;
  // 0 at formation: delta = 0 on the loading curve
  near_rel(friction::lammps_granular_force_pass(at(0.0), p).hysteresis_energy + 1.0, 1.0, "U(0) = 0", 1e-12);
  // dU/d(delta) = F at overlaps and separations (central differences)
  for (double delta : {-0.004, -0.001, 0.002, 0.01, 0.03}) {
    const double h = 1e-7;
    const double up = friction::lammps_granular_force_pass(at(delta + h), p).hysteresis_energy;
    const double um = friction::lammps_granular_force_pass(at(delta - h), p).hysteresis_energy;
    const double f = friction::lammps_granular_force_pass(at(delta), p).fn_elastic;
    near_rel((up - um) / (2 * h), f, "dU/d(delta) = F", 1e-5);
  }
  // pull-off as LAMMPS places it: a_p^3 = 9 pi coh R^2 / (4 E*), on the
  // stable branch (above the least delta, at a^3 = pi coh R^2 / (4 E*));
  // the stored energy there is what breaking loses
  const double ap = std::cbrt(9.0 * kPi * coh * R * R / (4.0 * estar));
  const auto delta_of = [&](double a) { return a * a / R - 2.0 * std::sqrt(kPi * coh * a / estar); };
  EXPECT_GT(ap, std::cbrt(kPi * coh * R * R / (4.0 * estar)));
  EXPECT_LT(delta_of(ap * 0.999), delta_of(ap));  // separating further, a still falls
  const double lost = friction::jkr_pulloff_energy(p, R);
  near_rel(friction::lammps_granular_force_pass(at(delta_of(ap) + 1e-12), p).hysteresis_energy, lost,
           "U at pull-off", 1e-6);
  EXPECT_GT(lost, 0.0);
}

TEST(LammpsGranularJkr, WallRule) {
  // fix wall/gran granular jkr (LAMMPS 20210929): d = a_w^2/R - 2 sqrt(pi coh a_w / E*),
  // a_w^3 = 9 pi coh R / (4 E*), the grain's R; a contact while the wall's touch flag holds
  const GranularParams p = jkr();
  const double estar = 1e4, coh = 5.0;
  for (double R : {0.3, 1.0}) {
    const double aw = std::cbrt(9.0 * kPi * coh * R / (4.0 * estar));
    const double d = aw * aw / R - 2.0 * std::sqrt(kPi * coh * aw / estar);
    near_rel(friction::lammps_wall_jkr_pulloff_distance(p, R), d, "the wall's pulloff_distance", 1e-12);
    EXPECT_EQ(d > 0.0, R < 9.0 / 16.0);  // its sign: R < 9/16
    // a flat wall (Reff = R) at overlap delta, touching
    const auto wall_at = [&](double delta, bool touch) {
      friction::WallContactInput in;
      in.radi = R;
      in.mi = 1.0;
      in.delta[2] = R - delta;
      in.overlap = delta;
      in.touch = touch;
      return friction::lammps_granular_wall_force_pass(in, p, 0.0);
    };
    EXPECT_TRUE(wall_at(-0.5 * std::fabs(d), true).in_contact);
    EXPECT_FALSE(wall_at(0.5 * std::fabs(d), false).in_contact);
    // the stored energy counts from where the contact formed, overlap 0 (d > 0)
    // or -d (d < 0): U(delta) = int F d(delta) from there, the force pass's own
    // force integrated numerically (Simpson, 2000 intervals)
    const double formed = d > 0.0 ? 0.0 : -d;
    const auto work_from_formation = [&](double delta) {
      const int n = 2000;
      const double h = (delta - formed) / n;
      double sum = wall_at(formed, true).fn_elastic + wall_at(delta, true).fn_elastic;
      for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * wall_at(formed + k * h, true).fn_elastic;
      return sum * h / 3.0;
    };
    for (double delta : {formed + 0.02, formed + 0.002})
      near_rel(wall_at(delta, true).hysteresis_energy, work_from_formation(delta), "U = int F d(delta)", 1e-8);
    // what a break loses: U at overlap -d (d > 0), the same integral; nothing for d < 0
    const double lost = friction::lammps_wall_jkr_break_energy(p, R, 0.0);
    if (d > 0.0)
      near_rel(lost, work_from_formation(-d), "U at the break = int F d(delta) to -d", 1e-8);
    else
      EXPECT_EQ(lost, 0.0);
    // the contact radius of the loading curve: delta(a(delta)) = delta
    for (double delta : {-0.5 * std::fabs(d), 0.01}) {
      const double a = friction::jkr_contact_radius(delta * R, estar, coh, R);
      near_rel(a * a / R - 2.0 * std::sqrt(kPi * coh * a / estar) + 1.0, delta + 1.0, "delta(a(delta))", 1e-12);
    }
  }
}
