// The contact of a grain with a fix wall/gran wall (contact_law.h,
// wall_law_force_pass; contact_power.h, wall_contact_forces and
// wall_power_input) against closed forms written here: the Hertz contact of a
// sphere with a plane (R* = the grain's radius, m* = its mass), the slip of
// the contact point of a spinning grain on a moving wall, the Coulomb cap, and
// the power balance of the grain, F . v + T . omega = F . v_wall + F_n^el v_n
// - (every dissipation and the sticking-spring work), with T = -(R - overlap/2)
// en x F_t the torque LIGGGHTS applies.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace friction;

namespace {
constexpr double kRel = 1e-12;
constexpr double kPiHere = 3.14159265358979323846;

void expect_rel(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, kRel * std::fabs(want) + 1e-300) << what;
}

// A grain of radius 1 and mass 2 above a wall (the plane z = 0), overlapping
// it by 0.01: its centre at z = 0.99, en = +z. It approaches at -0.3, slides
// along x at 0.2 against a wall that moves at 0.05 along x, and spins about y.
constexpr double kR = 1.0, kM = 2.0, kOverlap = 0.01, kVn = -0.3;
WallContactInput on_wall() {
  WallContactInput in;
  in.delta[2] = kR - kOverlap;
  in.overlap = kOverlap;
  in.radi = kR;
  in.mi = kM;
  in.v_i[0] = 0.2;
  in.v_i[2] = kVn;
  in.omega_i[1] = 0.1;
  in.v_wall[0] = 0.05;
  return in;
}
// The contact point's slip along x: (v - v_wall)_x - ((R - overlap/2) omega x en)_x
// with omega = 0.1 y^, en = z^: (omega x en)_x = 0.1.
constexpr double kSlipX = 0.2 - 0.05 - (kR - 0.5 * kOverlap) * 0.1;

ContactLaw hertz(double y_eff, double g_eff, double e) {
  ContactLaw p;
  p.normal = NormalLaw::kHertz;
  p.y_eff = y_eff;
  p.g_eff = g_eff;
  p.beta = restitution_beta(e);
  p.mu = 0.4;
  return p;
}
}  // namespace

TEST(WallContact, HertzOnAPlane) {
  const double y = 5e4, g = 2e4, e = 0.6;
  const ContactForcePass c = wall_contact_kernel(hertz(y, g, e))(on_wall(), hertz(y, g, e), kSlidingEps);
  ASSERT_TRUE(c.in_contact);
  const double a = std::sqrt(kR * kOverlap);  // R* = R: the wall is flat
  expect_rel(c.deltan, kOverlap, "overlap");
  expect_rel(c.en[2], 1.0, "en from the wall to the grain");
  expect_rel(c.vn, kVn, "vn");
  expect_rel(c.kn, 4.0 / 3.0 * y * a, "kn = 4/3 Y* sqrt(R delta)");
  expect_rel(c.kt, 8.0 * g * a, "kt = 8 G* sqrt(R delta)");
  const double l = std::log(e), beta = l / std::sqrt(l * l + kPiHere * kPiHere);
  // m* = the grain's mass
  expect_rel(c.gamman, -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * y * a * kM), "gamman");
  expect_rel(c.gammat, -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(8.0 * g * a * kM), "gammat");
  expect_rel(c.fn_elastic, 4.0 / 3.0 * y * std::sqrt(kR) * std::pow(kOverlap, 1.5), "F_el");
  expect_rel(c.fn, c.fn_elastic - c.gamman * kVn, "Fn");
  expect_rel(c.vtr[0], kSlipX, "slip of the contact point, wall velocity and spin included");
  EXPECT_EQ(c.vtr[1], 0.0);
}

TEST(WallContact, HertzStiffnessAndTheSlidingCap) {
  ContactLaw p;
  p.k_n = 1e5;
  p.k_t = 4e4;
  p.gamma_n = 30.0;
  p.gamma_t = 10.0;
  p.mu = 0.3;
  const double a = std::sqrt(kR * kOverlap);
  for (const double shear_x : {1e-3, 1.0}) {  // sticking, sliding
    WallContactInput in = on_wall();
    in.shear[0] = shear_x;
    const ContactForcePass c = wall_contact_kernel(p)(in, p, kSlidingEps);
    ASSERT_TRUE(c.in_contact);
    expect_rel(c.kn, a * p.k_n, "kn = sqrt(R delta) k_n");
    expect_rel(c.gamman, a * kM * p.gamma_n, "gamman = sqrt(R delta) m gamma_n");
    const double kt = a * p.k_t, gammat = a * kM * p.gamma_t;
    const double fn = a * p.k_n * kOverlap - a * kM * p.gamma_n * kVn;
    const bool sliding = kt * shear_x > p.mu * fn;
    EXPECT_EQ(c.sliding, shear_x == 1.0);
    EXPECT_EQ(c.sliding, sliding);
    const double ft = sliding ? -p.mu * fn : -kt * shear_x - gammat * kSlipX;
    expect_rel(c.f_t[0], ft, sliding ? "F_t = -mu Fn (capped)" : "F_t = -kt shear - gammat slip");
  }
  WallContactInput apart = on_wall();
  apart.overlap = -1e-6;
  EXPECT_FALSE(wall_contact_kernel(p)(apart, p, kSlidingEps).in_contact);
}

TEST(WallContact, PowerBalanceOfTheGrain) {
  // Full-step velocities other than the force pass's: F . v + T . omega of the
  // grain = F . v_wall + F_el v_n - Gamma_n - Gamma_s - Gamma_t - sticking-spring work.
  const ContactLaw p = hertz(5e4, 2e4, 0.5);
  for (const double shear_x : {1e-4, 1.0}) {
    WallContactInput in = on_wall();
    in.shear[0] = shear_x;
    in.v_wall[1] = -0.02;
    const ContactForcePass c = wall_contact_kernel(p)(in, p, kSlidingEps);
    const double v[3] = {0.15, -0.04, -0.25}, w[3] = {0.3, 0.1, -0.2}, zero[3] = {0, 0, 0};
    const ContactRates r = contact_rates(wall_contact_forces(in, c), v, in.v_wall, w, zero);
    double f[3];
    total_force(c, f);
    const double cr = kR - 0.5 * kOverlap;
    // T = -cr en x F_t, en = z^: (F_t,y cr, -F_t,x cr, 0)
    const double torque[3] = {cr * c.f_t[1], -cr * c.f_t[0], 0.0};
    const double power = f[0] * v[0] + f[1] * v[1] + f[2] * v[2] + torque[0] * w[0] + torque[1] * w[1];
    const double vn = v[2] - in.v_wall[2];
    const double balance = wall_power_input(c, in.v_wall) + c.fn_elastic * vn - r.gamma_n - r.gamma_s_actual -
                           r.gamma_t_damp - r.sticking_spring_power;
    EXPECT_NEAR(power, balance, kRel * (std::fabs(power) + std::fabs(c.fn_elastic * vn))) << shear_x;
    expect_rel(wall_power_input(c, in.v_wall), f[0] * 0.05 + f[1] * -0.02, "F . v_wall");
    EXPECT_EQ(c.sliding, shear_x == 1.0);
    EXPECT_GT(c.sliding ? r.gamma_s_actual : r.gamma_t_damp, 0.0);
  }
  // at the force pass's own velocities: the same rates as wall_rates_at_force_pass
  const WallContactInput in = on_wall();
  const ContactForcePass c = wall_contact_kernel(p)(in, p, kSlidingEps);
  const double zero[3] = {0, 0, 0};
  const ContactRates a = contact_rates(wall_contact_forces(in, c), in.v_i, in.v_wall, in.omega_i, zero);
  const ContactRates b = wall_rates_at_force_pass(in, c);
  EXPECT_EQ(a.gamma_n, b.gamma_n);
  EXPECT_EQ(a.gamma_t_damp, b.gamma_t_damp);
  EXPECT_EQ(a.sticking_spring_power, b.sticking_spring_power);
}
