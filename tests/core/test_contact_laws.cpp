// The normal laws hertz, hooke, hooke/stiffness and the tangential law
// no_history (contact_normal.h, contact_tangential.h, contact_law.h) against
// closed forms written here independently: the Hertz contact of two spheres
// (k_n = 4/3 Y* sqrt(R* delta), F = 4/3 Y* sqrt(R*) delta^1.5), the material
// constants as LIGGGHTS defines them, the damped linear oscillator (restitution
// and contact time of a spring-dashpot), the Hertz maximum overlap that
// hooke's characteristicVelocity is built to match, and the Coulomb cap of the
// viscous tangential force.
#include <gtest/gtest.h>

#include <cmath>

#include "core/arg_error.h"
#include "core/contact_law.h"
#include "core/contact_power.h"
#include "core/restitution.h"

using namespace friction;

namespace {
constexpr double kRel = 1e-12;
constexpr double kPiHere = 3.14159265358979323846;

void expect_rel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

// Spheres of radii 1 and 0.5 and masses 2 and 1 (meff = 2/3, R* = 1/3),
// centres 1.49 apart along x (overlap 0.01), i approaching at vn = -0.3 with a
// tangential velocity along y and spins.
ContactInput pair() {
  ContactInput in;
  in.delta[0] = 1.49;
  in.radi = 1.0;
  in.radj = 0.5;
  in.mi = 2.0;
  in.mj = 1.0;
  in.v_i[0] = -0.3;
  in.v_i[1] = 0.2;
  in.omega_i[2] = 0.1;
  in.omega_j[2] = -0.4;
  return in;
}
constexpr double kMeff = 2.0 / 3.0, kReff = 1.0 / 3.0, kDelta = 0.01, kVn = -0.3;

// LIGGGHTS' material constants, written from their definitions: Y, nu of two types.
constexpr double kY1 = 7e4, kNu1 = 0.3, kY2 = 2e4, kNu2 = 0.45;
double y_star() { return 1.0 / ((1 - kNu1 * kNu1) / kY1 + (1 - kNu2 * kNu2) / kY2); }
double g_star() { return 1.0 / (2 * (2 - kNu1) * (1 + kNu1) / kY1 + 2 * (2 - kNu2) * (1 + kNu2) / kY2); }

ContactLaw hertz_law(double e) {
  ContactLaw p;
  p.normal = NormalLaw::kHertz;
  p.y_eff = effective_youngs_modulus(kY1, kNu1, kY2, kNu2);
  p.g_eff = effective_shear_modulus(kY1, kNu1, kY2, kNu2);
  p.beta = restitution_beta(e);
  p.mu = 0.4;
  return p;
}
}  // namespace

TEST(ContactLaws, MaterialConstantsAsLiggghtsDefinesThem) {
  expect_rel(effective_youngs_modulus(kY1, kNu1, kY2, kNu2), y_star(), "Y*");
  expect_rel(effective_shear_modulus(kY1, kNu1, kY2, kNu2), g_star(), "G*");
  // equal grains: Y* = Y / (2 (1 - nu^2)), G* = Y / (4 (2 - nu)(1 + nu))
  expect_rel(effective_youngs_modulus(kY1, kNu1, kY1, kNu1), kY1 / (2 * (1 - kNu1 * kNu1)), "Y* equal");
  expect_rel(effective_shear_modulus(kY1, kNu1, kY1, kNu1), kY1 / (4 * (2 - kNu1) * (1 + kNu1)), "G* equal");
  const double e = 0.6, l = std::log(e);
  expect_rel(restitution_beta(e), l / std::sqrt(l * l + kPiHere * kPiHere), "beta");
  EXPECT_EQ(restitution_beta(1.0), 0.0);  // elastic: no damping
}

TEST(ContactLaws, HertzCoefficientsAndForce) {
  const double e = 0.6;
  const ContactLaw p = hertz_law(e);
  const ContactForcePass c = contact_force_pass(pair(), p);
  ASSERT_TRUE(c.in_contact);
  const double a = std::sqrt(kReff * kDelta);  // contact radius
  expect_rel(c.kn, 4.0 / 3.0 * y_star() * a, "kn = 4/3 Y* sqrt(R* delta)");
  expect_rel(c.kt, 8.0 * g_star() * a, "kt = 8 G* sqrt(R* delta)");
  // gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 Y* sqrt(R* delta); gamma_t with S_t = 8 G* sqrt(R* delta)
  const double l = std::log(e), beta = l / std::sqrt(l * l + kPiHere * kPiHere);
  expect_rel(c.gamman, -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * y_star() * a * kMeff), "gamman");
  expect_rel(c.gammat, -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(8.0 * g_star() * a * kMeff), "gammat");
  // Hertz: F = 4/3 Y* sqrt(R*) delta^1.5 plus the viscous part
  expect_rel(c.fn_elastic, 4.0 / 3.0 * y_star() * std::sqrt(kReff) * std::pow(kDelta, 1.5), "F_el");
  expect_rel(c.fn_viscous, -c.gamman * kVn, "F_visc");
  expect_rel(hertz_elastic_energy(c), 0.4 * c.fn_elastic * kDelta, "U = 0.4 F delta");
  expect_rel(elastic_energy(NormalLaw::kHertz, c), 8.0 / 15.0 * y_star() * std::sqrt(kReff) * std::pow(kDelta, 2.5),
             "U = 8/15 Y* sqrt(R*) delta^2.5");
  ContactLaw off = p;
  off.tangential_damping = false;
  EXPECT_EQ(contact_force_pass(pair(), off).gammat, 0.0);
}

TEST(ContactLaws, HookeStiffnessMatchesHertzMaximumOverlapAtTheCharacteristicVelocity) {
  ContactLaw p;
  p.normal = NormalLaw::kHooke;
  p.y_eff = y_star();
  p.char_vel = 0.7;
  p.log_e = std::log(0.5);
  const ContactForcePass c = contact_force_pass(pair(), p);
  ASSERT_TRUE(c.in_contact);
  // Hertz's maximum overlap at impact speed v: (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5);
  // a linear spring's: v sqrt(m*/k). LIGGGHTS' hooke k makes them equal at v_c.
  const double v = p.char_vel;
  const double hertz_max = std::pow(15.0 * kMeff * v * v / (16.0 * y_star() * std::sqrt(kReff)), 0.4);
  expect_rel(v * std::sqrt(kMeff / c.kn), hertz_max, "hooke max overlap at v_c = Hertz's");
  expect_rel(c.kt, c.kn, "kt = kn");
  // gamma_n = sqrt(4 m* k ln^2 e / (ln^2 e + pi^2)): the critical-damping ratio of e
  const double l = std::log(0.5);
  expect_rel(c.gamman, std::sqrt(4.0 * kMeff * c.kn * l * l / (l * l + kPiHere * kPiHere)), "gamman");
  expect_rel(c.gammat, c.gamman, "gammat = gamman");
  expect_rel(c.fn, c.kn * kDelta - c.gamman * kVn, "Fn");
  expect_rel(elastic_energy(NormalLaw::kHooke, c), 0.5 * c.kn * kDelta * kDelta, "U = k delta^2 / 2");
  // no overlap dependence
  ContactInput deeper = pair();
  deeper.delta[0] = 1.45;
  expect_rel(contact_force_pass(deeper, p).kn, c.kn, "kn independent of the overlap");
}

TEST(ContactLaws, HookeStiffnessCoefficients) {
  ContactLaw p;
  p.normal = NormalLaw::kHookeStiffness;
  p.k_n = 3e4;
  p.k_t = 1e4;
  p.gamma_n = 20.0;
  p.gamma_t = 5.0;
  p.nktv2p = 2.0;
  const ContactForcePass c = contact_force_pass(pair(), p);
  expect_rel(c.kn, 1.5e4, "kn = k_n / nktv2p");
  expect_rel(c.kt, 5e3, "kt = k_t / nktv2p");
  expect_rel(c.gamman, kMeff * 20.0, "gamman = meff gamma_n");
  expect_rel(c.gammat, kMeff * 5.0, "gammat = meff gamma_t");
  expect_rel(c.fn_elastic, 1.5e4 * kDelta, "F_el = kn delta");
}

TEST(ContactLaws, LimitForceClipsEveryLaw) {
  ContactInput in = pair();
  in.v_i[0] = 300.0;  // separating fast: the damping outweighs the spring
  for (NormalLaw law : {NormalLaw::kHertz, NormalLaw::kHooke, NormalLaw::kHookeStiffness}) {
    ContactLaw p = hertz_law(0.2);
    p.normal = law;
    p.log_e = std::log(0.2);
    p.char_vel = 1.0;
    p.k_n = 3e4;
    p.gamma_n = 20.0;
    EXPECT_LT(contact_force_pass(in, p).fn, 0.0) << normal_law_name(law);
    p.limit_force = true;
    const ContactForcePass c = contact_force_pass(in, p);
    EXPECT_EQ(c.fn, 0.0) << normal_law_name(law);
    EXPECT_TRUE(c.force_limited);
    expect_rel(c.fn_viscous, -c.fn_elastic, "limited: the viscous part cancels the elastic one");
  }
}

TEST(ContactLaws, NoHistoryIsViscousUpToTheCoulombCap) {
  ContactLaw p = hertz_law(0.6);
  p.tangential = TangentialLaw::kNoHistory;
  ContactInput in = pair();
  in.shear[1] = 1e9;  // ignored by no_history
  // contact-point velocity: vt = (0, 0.2, 0) minus (cri w_i + crj w_j) x en, en = +x
  const double cri = 1.0 - 0.005, crj = 0.5 - 0.005;
  const double vty = 0.2 - (cri * 0.1 + crj * -0.4) * 1.0;
  p.mu = 1e6;  // sticking: F_t = -gammat v_t
  ContactForcePass c = contact_force_pass(in, p);
  EXPECT_FALSE(c.sliding);
  expect_rel(c.vtr[1], vty, "vtr");
  expect_rel(c.f_t[1], -c.gammat * vty, "sticking: -gammat vtr");
  EXPECT_EQ(c.f_t[0], 0.0);
  p.mu = 1e-3;  // sliding: |F_t| = mu |Fn| against the slip
  c = contact_force_pass(in, p);
  EXPECT_TRUE(c.sliding);
  expect_rel(c.f_t[1], -1e-3 * std::fabs(c.fn) * (vty > 0 ? 1 : -1), "sliding: mu |Fn|");
  // rates: all of -F_t.v_t is dissipation (sliding) or damping (sticking), no spring work
  in.shear[1] = 0.0;
  ContactRates r = rates_at_force_pass(in, c);
  expect_rel(r.gamma_s_actual, -c.f_t[1] * vty, "sliding power");
  p.mu = 1e6;
  c = contact_force_pass(in, p);
  r = rates_at_force_pass(in, c);
  expect_rel(r.gamma_t_damp, c.gammat * vty * vty, "damping power gammat vt^2");
  EXPECT_EQ(r.sticking_spring_power, 0.0);
  p.tangential_damping = false;  // no tangential force at all
  c = contact_force_pass(in, p);
  EXPECT_EQ(c.f_t[1], 0.0);
}

TEST(ContactLaws, HistoryTangentialIsTheSameForEveryNormalLaw) {
  // the Coulomb cap with the normal law's own kt and Fn
  ContactLaw p = hertz_law(0.6);
  ContactInput in = pair();
  in.shear[1] = 1e-2;
  const ContactForcePass c = contact_force_pass(in, p);
  const double cap = p.mu * std::fabs(c.fn), spring = c.kt * 1e-2;
  ASSERT_GT(spring, cap);
  EXPECT_TRUE(c.sliding);
  expect_rel(c.f_t[1], -cap, "capped at mu |Fn|");
  in.shear[1] = 1e-2 * cap / spring * 0.5;
  const ContactForcePass s = contact_force_pass(in, p);
  EXPECT_FALSE(s.sliding);
  expect_rel(s.f_t[1], -s.kt * in.shear[1] - s.gammat * s.vtr[1], "sticking: spring and damping");
}

TEST(ContactLaws, NamesRoundTrip) {
  for (NormalLaw l : {NormalLaw::kHertzStiffness, NormalLaw::kHertz, NormalLaw::kHooke, NormalLaw::kHookeStiffness,
                      NormalLaw::kHookeHysteresis}) {
    NormalLaw back = NormalLaw::kHertz;
    ASSERT_TRUE(normal_law_from_name(normal_law_name(l), &back));
    EXPECT_EQ(back, l);
  }
  NormalLaw n = NormalLaw::kHooke;
  EXPECT_FALSE(normal_law_from_name("thornton_ning", &n));  // (hooke/hysteresis is modelled since issue 26)
  EXPECT_EQ(n, NormalLaw::kHooke);
  TangentialLaw t = TangentialLaw::kHistory;
  EXPECT_TRUE(tangential_law_from_name("no_history", &t));
  EXPECT_EQ(t, TangentialLaw::kNoHistory);
  EXPECT_FALSE(tangential_law_from_name("tan_luding", &t));
}

// ---- binary collisions (restitution.h) under the Hooke laws: the damped
// linear oscillator gives e = exp(-pi zeta / sqrt(1 - zeta^2)) and the contact
// time pi / sqrt(k/m - (gamma/2m)^2), zeta = gamma / (2 sqrt(m k)).
namespace {
CollisionSetup hooke_grains(NormalLaw law) {
  CollisionSetup s;
  s.law = law;
  s.d_i = s.d_j = 0.002;
  s.rho = 2500.0;
  s.y_eff = 5e7;
  s.char_vel = 0.5;
  s.restitution = 0.4;
  s.k_n = 800.0;       // hooke/stiffness [N/m]
  s.gamma_n = 3000.0;  // [1/s]
  s.dt = 1.0;
  return s;
}
double meff_of(const CollisionSetup& s) { return 0.5 * s.rho * kPiHere / 6.0 * s.d_i * s.d_i * s.d_i; }
}  // namespace

TEST(ContactLaws, HookeCollisionsAreDampedOscillators) {
  for (NormalLaw law : {NormalLaw::kHooke, NormalLaw::kHookeStiffness}) {
    CollisionSetup s = hooke_grains(law);
    const double m = meff_of(s), k = elastic_constant(s);
    const double gamma = law == NormalLaw::kHooke ? std::sqrt(4 * m * k * std::pow(std::log(0.4), 2) /
                                                              (std::pow(std::log(0.4), 2) + kPiHere * kPiHere))
                                                  : m * s.gamma_n;
    const double zeta = gamma / (2 * std::sqrt(m * k));
    const double t_damped = kPiHere / std::sqrt(k / m - std::pow(gamma / (2 * m), 2));
    s.dt = t_damped / 2000.0;
    const CollisionResult r = head_on_collision(s, 0.3);
    // hooke: LIGGGHTS' damping is built to give e = coefficientRestitution
    const double e_exact = std::exp(-kPiHere * zeta / std::sqrt(1 - zeta * zeta));
    if (law == NormalLaw::kHooke) EXPECT_NEAR(e_exact, 0.4, 1e-12);
    EXPECT_NEAR(r.e, e_exact, 2e-3) << normal_law_name(law);
    EXPECT_NEAR(r.contact_time / t_damped, 1.0, 2e-3) << normal_law_name(law);
    EXPECT_NEAR(collision_time(s, 0.3), kPiHere * std::sqrt(m / k), 1e-15);  // elastic
    EXPECT_NEAR(collision_max_overlap(s, 0.3), 0.3 * std::sqrt(m / k), 1e-15);
  }
}

TEST(ContactLaws, HertzCollisionRestitutionIsNearlyTheInputAndVelocityIndependent) {
  // LIGGGHTS' hertz damping (gamma ~ sqrt(S_n m*)) makes e depend weakly on v
  // only; this checks the tool answers for hertz grains as the law is built.
  CollisionSetup s;
  s.law = NormalLaw::kHertz;
  s.d_i = s.d_j = 0.002;
  s.rho = 2500.0;
  s.y_eff = effective_youngs_modulus(5e7, 0.3, 5e7, 0.3);
  s.restitution = 0.5;
  double e[2];
  const double v[2] = {0.1, 1.0};
  for (int k = 0; k < 2; ++k) {
    s.dt = collision_time(s, v[k]) / 500.0;
    e[k] = head_on_collision(s, v[k]).e;
  }
  EXPECT_NEAR(e[0], e[1], 1e-3);
  EXPECT_NEAR(e[0], 0.5, 0.05);
  // Hertz's contact time with K = 4/3 Y* sqrt(R*)
  const double K = 4.0 / 3.0 * s.y_eff * std::sqrt(0.0005);
  EXPECT_NEAR(elastic_constant(s) / K, 1.0, 1e-15);
  // inverse: the coefficientRestitution that gives e = 0.7 at 0.5 m/s
  s.dt = collision_time(s, 0.5) / 200.0;
  const CollisionSetup fit = damping_for_restitution(s, 0.5, 0.7);
  EXPECT_NEAR(head_on_collision(fit, 0.5).e, 0.7, 1e-8);
}

TEST(ContactLaws, CollisionBadInputNamesTheField) {
  CollisionSetup s = hooke_grains(NormalLaw::kHooke);
  s.dt = 1e-7;
  s.char_vel = 0.0;
  try {
    head_on_collision(s, 0.3);
    FAIL() << "no throw";
  } catch (const ArgError& e) {
    EXPECT_EQ(e.keyword(), "char_vel");
  }
  s = hooke_grains(NormalLaw::kHertz);
  s.dt = 1e-7;
  s.restitution = 1.5;
  try {
    head_on_collision(s, 0.3);
    FAIL() << "no throw";
  } catch (const ArgError& e) {
    EXPECT_EQ(e.keyword(), "restitution");
  }
}

TEST(ContactLaws, KernelOfTheLawIsTheDispatchedOne) {
  // compute dissipation picks the kernel once per run: the same forces as the
  // per-contact switch, for every pair of models; the same elastic energy
  ContactInput in = pair();
  in.shear[1] = 1e-4;
  for (NormalLaw n : {NormalLaw::kHertzStiffness, NormalLaw::kHertz, NormalLaw::kHooke, NormalLaw::kHookeStiffness})
    for (TangentialLaw t : {TangentialLaw::kHistory, TangentialLaw::kNoHistory}) {
      ContactLaw p = hertz_law(0.5);
      p.normal = n;
      p.tangential = t;
      p.k_n = 3e4;
      p.k_t = 1e4;
      p.gamma_n = 20.0;
      p.gamma_t = 5.0;
      p.log_e = std::log(0.5);
      p.char_vel = 1.0;
      const ContactForcePass a = contact_force_pass(in, p), b = contact_kernel(p)(in, p, kSlidingEps);
      EXPECT_EQ(a.fn, b.fn) << normal_law_name(n) << " " << tangential_law_name(t);
      EXPECT_EQ(a.f_t[1], b.f_t[1]);
      EXPECT_EQ(a.sliding, b.sliding);
      EXPECT_EQ(elastic_energy_factor(n) * a.fn_elastic * a.deltan, elastic_energy(n, a));
    }
  EXPECT_EQ(elastic_energy_factor(NormalLaw::kHertz), 0.4);
  EXPECT_EQ(elastic_energy_factor(NormalLaw::kHertzStiffness), 0.4);
  EXPECT_EQ(elastic_energy_factor(NormalLaw::kHooke), 0.5);
  EXPECT_EQ(elastic_energy_factor(NormalLaw::kHookeStiffness), 0.5);
}
