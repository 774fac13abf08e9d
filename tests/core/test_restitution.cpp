// Binary head-on collision under the hertz/stiffness law: closed forms.
#include "core/restitution.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/arg_error.h"

namespace {

friction::CollisionSetup glass_like(double dt_over_tc = 1.0 / 200.0) {
  friction::CollisionSetup s;
  s.d_i = s.d_j = 1e-3;
  s.rho = 2500;
  s.k_n = 3.16e7;
  s.dt = dt_over_tc * friction::collision_time(s, 0.5);
  return s;
}

TEST(Restitution, ElasticContactTimeIsHertz) {
  // gamma_n = 0: e -> 1 and the contact time -> Hertz's closed form as dt -> 0.
  friction::CollisionSetup s = glass_like(1.0 / 2000.0);
  for (double v : {0.05, 0.5, 5.0}) {
    const auto c = friction::head_on_collision(s, v);
    const double th = friction::collision_time(s, v);
    EXPECT_NEAR(c.e, 1.0, 1e-5) << v;
    EXPECT_NEAR(c.contact_time / th, 1.0, 2.0 * s.dt / th) << v;  // resolved to a step
  }
}

TEST(Restitution, EqualSpheresContactTimeFormula) {
  // t_c = 2.48 d sqrt(rho/kn) v*^(-1/5) for equal spheres: Hertz's collision time
  // t_c = 2.94 x_max / v, x_max = (5 meff v^2 / (4 K))^(2/5) (Landau & Lifshitz,
  // Theory of Elasticity, Sect. 9; the viscoelastic law: Brilliantov et al.,
  // Phys. Rev. E 53, 5382 (1996)), with meff = rho pi d^3 / 12, K = kn sqrt(d/4):
  // 2.94 (5/4)^(2/5) (pi/6)^(2/5) = 2.48.
  friction::CollisionSetup s = glass_like();
  const double v = 0.3, root = std::sqrt(s.rho / s.k_n);
  EXPECT_NEAR(friction::collision_time(s, v) / (2.48 * s.d_i * root * std::pow(v * root, -0.2)), 1.0, 2.1e-3);  // 2.48 has 3 digits: +-0.005/2.48
}

TEST(Restitution, MaxOverlapIsHertz) {
  // Elastic: meff v^2/2 = (2/5) K delta_max^(5/2), K = kn sqrt(reff).
  friction::CollisionSetup s = glass_like(1.0 / 2000.0);
  const double v = 1.0, pi = 3.14159265358979;
  const double meff = s.rho * pi / 6 * 1e-9 / 2, K = s.k_n * std::sqrt(0.25e-3);
  const double dmax = std::pow(5.0 * meff * v * v / (4.0 * K), 0.4);
  EXPECT_NEAR(friction::head_on_collision(s, v).max_overlap / dmax, 1.0, 1e-4);
  EXPECT_NEAR(friction::collision_max_overlap(s, v) / dmax, 1.0, 1e-12);
}

TEST(Restitution, WeakDampingScalesAsVelocityToOneFifth) {
  // Viscoelastic Hertz (damping ~ sqrt(delta) vn): 1 - e = C gamma* v*^(1/5) + O(gamma*^2)
  // (Kuwabara-Kono, Brilliantov et al. 1996). Weak damping: 1 - e ~ 1e-3..1e-2.
  friction::CollisionSetup s = glass_like(1.0 / 2000.0);
  s.gamma_n = 0.02 / (s.d_i * s.d_i * std::sqrt(s.rho / s.k_n));  // gamma* = 0.02
  const double e1 = friction::head_on_collision(s, 0.01).e;
  const double e2 = friction::head_on_collision(s, 1.0).e;
  EXPECT_NEAR((1.0 - e2) / (1.0 - e1), std::pow(100.0, 0.2), 0.02 * std::pow(100.0, 0.2));
  // and linear in gamma* at fixed v
  s.gamma_n *= 2.0;
  const double e3 = friction::head_on_collision(s, 1.0).e;
  EXPECT_NEAR((1.0 - e3) / (1.0 - e2), 2.0, 0.04);
}

TEST(Restitution, FallsWithVelocityAndDamping) {
  friction::CollisionSetup s = glass_like();
  s.gamma_n = 2.0 / (s.d_i * s.d_i * std::sqrt(s.rho / s.k_n));
  double last = 1.0;
  for (double v : {0.01, 0.1, 1.0, 10.0}) {
    const double e = friction::head_on_collision(s, v).e;
    EXPECT_LT(e, last);
    last = e;
  }
}

TEST(Restitution, InverseRoundTrip) {
  friction::CollisionSetup s = glass_like(1.0 / 20.0);
  for (double e : {0.2, 0.5, 0.9}) {
    s.gamma_n = friction::gamma_n_for_restitution(s, 0.632, e);
    EXPECT_NEAR(friction::head_on_collision(s, 0.632).e, e, 1e-8) << e;
  }
}

TEST(Restitution, BadInputThrowsNamingTheField) {
  friction::CollisionSetup s = glass_like();
  try {
    s.k_n = -1;
    friction::head_on_collision(s, 1.0);
    FAIL();
  } catch (const friction::ArgError& e) {
    EXPECT_EQ(e.keyword(), "k_n");
  }
  s = glass_like();
  EXPECT_THROW(friction::head_on_collision(s, 0.0), friction::ArgError);
  EXPECT_THROW(friction::gamma_n_for_restitution(s, 1.0, 1.5), friction::ArgError);
  EXPECT_THROW(friction::gamma_n_for_restitution(s, 1.0, 0.0), friction::ArgError);
}

}  // namespace
