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

}  // namespace
