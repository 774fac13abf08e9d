// The guard's bounds against what they claim, measured on binary collisions
// integrated as LIGGGHTS integrates them (src/core/restitution.h).
#include "core/timestep_guard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/arg_error.h"
#include "core/restitution.h"

namespace {

friction::CollisionSetup grains() {
  friction::CollisionSetup s;
  s.d_i = s.d_j = 1e-3;
  s.rho = 2500;
  s.k_n = 3.16e7;
  return s;
}

double restitution_at(double dt_over_tc, double gstar, double v) {
  friction::CollisionSetup s = grains();
  s.dt = dt_over_tc * friction::collision_time(s, v);
  s.gamma_n = gstar / (s.d_i * s.d_i * std::sqrt(s.rho / s.k_n));
  return friction::head_on_collision(s, v).e;
}

TEST(TimestepGuard, AccuracyBoundKeepsRestitutionWithinOnePercent) {
  // converged reference at t_c / 500; then the guard's two fractions: |e error|
  // <= 0.01 at t_c/10 and <= 0.005 at t_c/20 (measured up to 0.006 and 0.004)
  for (double v : {0.1, 0.632, 6.32}) {
    for (double gstar : {0.0, 1.0, 5.2}) {
      const double ref = restitution_at(1.0 / 500.0, gstar, v);
      EXPECT_NEAR(restitution_at(friction::kAccuracyDtFraction, gstar, v), ref, 0.01) << v << " " << gstar;
      EXPECT_NEAR(restitution_at(friction::kRecommendedDtFraction, gstar, v), ref, 0.005) << v << " " << gstar;
    }
  }
}

TEST(TimestepGuard, StabilityBoundIsWhereCollisionsBreak) {
  // beyond 0.3 t_c the restitution is off by tens of percent (or energy is created)
  for (double v : {0.1, 0.632}) {
    const double ref = restitution_at(1.0 / 500.0, 5.2, v);
    EXPECT_GT(std::fabs(restitution_at(1.5 * friction::kStabilityDtFraction, 5.2, v) / ref - 1.0), 0.2) << v;
  }
}

TEST(TimestepGuard, Verdicts) {
  const friction::CollisionSetup s = grains();
  const double tc_fast = friction::collision_time(s, 5.0), tc_slow = friction::collision_time(s, 0.632);
  auto a = friction::timestep_advice(1e-3, 2500, 3.16e7, 0.632, 5.0, 0.05 * tc_fast);
  EXPECT_DOUBLE_EQ(a.t_c_fast, tc_fast);
  EXPECT_DOUBLE_EQ(a.recommended_dt, tc_fast / 20);
  EXPECT_FALSE(a.coarse);
  EXPECT_FALSE(a.unstable);
  a = friction::timestep_advice(1e-3, 2500, 3.16e7, 0.632, 5.0, 0.15 * tc_fast);
  EXPECT_TRUE(a.coarse);
  EXPECT_FALSE(a.unstable);
  a = friction::timestep_advice(1e-3, 2500, 3.16e7, 0.632, 5.0, 0.31 * tc_slow);
  EXPECT_TRUE(a.unstable);
  a = friction::timestep_advice(1e-3, 2500, 3.16e7, 0.0, 5.0, 10 * tc_slow);  // no pressure scale: no verdict
  EXPECT_FALSE(a.unstable);
  EXPECT_THROW(friction::timestep_advice(0, 2500, 3.16e7, 0.632, 5.0, 1e-6), friction::ArgError);
  EXPECT_THROW(friction::timestep_advice(1e-3, 2500, 3.16e7, 0.632, 5.0, -1), friction::ArgError);
}

TEST(TimestepGuard, ExtremeSpeedsGiveAFiniteAdviceOrANamedError) {
  // v^2 overflows above ~1e154 and underflows below ~1e-154: the collision
  // time t_c ~ v^(-1/5) must stay finite and positive (it used to print
  // "recommended dt <= inf" at 1e308 and a false "use dt <= 0" at 1e-300)
  const friction::CollisionSetup s = grains();
  for (double v : {1e-300, 1e-200, 1e-160, 1e160, 1e200, 1e308}) {
    const double t = friction::collision_time(s, v);
    EXPECT_TRUE(std::isfinite(t) && t > 0.0) << v;
    // Hertz: t_c scales as v^(-1/5) exactly
    EXPECT_NEAR(std::log(t / friction::collision_time(s, 1.0)), -0.2 * std::log(v), 1e-9 * std::fabs(std::log(v)))
        << v;
  }
  const auto slow = friction::timestep_advice(1e-3, 2500, 3.16e7, 1e-300, 1e-300, 1e-6);
  EXPECT_FALSE(slow.unstable);  // the slowest collisions are the longest: any sane dt resolves them
  EXPECT_GT(slow.recommended_dt, 1e-6);
  const auto fast = friction::timestep_advice(1e-3, 2500, 3.16e7, 1e308, 1e308, 1e-6);
  EXPECT_TRUE(std::isfinite(fast.recommended_dt) && fast.recommended_dt > 0.0);
  EXPECT_TRUE(fast.coarse);
}

TEST(TimestepGuard, ImpactSpeedRule) {
  friction::ImpactScene s;
  s.fastest_grain = 0.5;
  s.rho_min = 2500;
  s.d_min = 1e-3;
  auto v = friction::impact_speeds(s);  // nothing else: twice the fastest grain, no stability speed
  EXPECT_EQ(v.v_max, 1.0);
  EXPECT_EQ(v.v_p, 0.0);
  s.gravity = 9.81;  // under gravity sqrt(g d) gives v_p; v_max stays the grains' when larger
  v = friction::impact_speeds(s);
  EXPECT_DOUBLE_EQ(v.v_p, std::sqrt(9.81e-3));
  EXPECT_EQ(v.v_max, 1.0);
  s.fastest_grain = 0.0;  // at rest: sqrt(g d) for both
  v = friction::impact_speeds(s);
  EXPECT_DOUBLE_EQ(v.v_max, std::sqrt(9.81e-3));
  EXPECT_STREQ(v.source, "sqrt(g d) under gravity");
  s.wall = true;  // a wall fix: the pressure velocity and the walls' relative speed
  s.pressure = 1000;
  s.wall_vx = 0.2;
  v = friction::impact_speeds(s);
  EXPECT_DOUBLE_EQ(v.v_p, std::sqrt(1000.0 / 2500));
  EXPECT_DOUBLE_EQ(v.v_max, std::sqrt(1000.0 / 2500));
  s.wall_vx = 1.0;
  v = friction::impact_speeds(s);
  EXPECT_EQ(v.v_max, 2.0);
  EXPECT_STREQ(v.source, "the walls' relative speed 2|vx|");
  s.keyword = 3.0;  // the keyword overrides all
  v = friction::impact_speeds(s);
  EXPECT_EQ(v.v_p, 3.0);
  EXPECT_EQ(v.v_max, 3.0);
}

}  // namespace
