// fix pressure/wall's outputs (src/core/pressure_wall_outputs.h) on
// hand-made wall forces with closed-form answers.
#include <gtest/gtest.h>

#include "core/pressure_wall_outputs.h"

using namespace friction;

TEST(PressureWallOutputs, StressesGapPowers) {
  WallForceSums s;
  s.top_force[0] = -3.0, s.top_force[1] = 20.0;     // the grains push the top wall up and drag it back
  s.bottom_force[0] = 5.0, s.bottom_force[1] = -18.0;
  s.top_y = 10 * 0.03, s.bottom_y = 10 * 0.01;     // 10 grains each, centroids 0.03 and 0.01
  const WallMotion m{0.5, -0.5, 0.002};
  TrapezoidWork w;
  w.work = 7.0;
  double out[wall::kNumColumns], top = 0, bottom = 0;
  pressure_wall_columns(s, 10, 10, m, 0.01, 2000.0, w, out, &top, &bottom);
  using namespace wall;
  EXPECT_DOUBLE_EQ(top, 0.03);
  EXPECT_DOUBLE_EQ(bottom, 0.01);
  EXPECT_DOUBLE_EQ(out[kGap], 0.02);
  EXPECT_DOUBLE_EQ(out[kSigmaTop], 2000.0);
  EXPECT_DOUBLE_EQ(out[kSigmaBottom], 1800.0);
  EXPECT_DOUBLE_EQ(out[kTarget], 2000.0);
  EXPECT_DOUBLE_EQ(out[kShear], (5.0 + 3.0) / 0.02);
  EXPECT_DOUBLE_EQ(out[kShearTop], 300.0);
  EXPECT_DOUBLE_EQ(out[kShearBottom], 500.0);
  EXPECT_DOUBLE_EQ(out[kShearRate], 1.0 / 0.02);
  // power into the grains: -(F_top . V_top + F_bottom . V_bottom)
  EXPECT_DOUBLE_EQ(out[kPowerShear], -(-3.0 * 0.5 + 5.0 * -0.5));
  EXPECT_DOUBLE_EQ(out[kPowerPiston], -20.0 * 0.002);
  EXPECT_DOUBLE_EQ(out[kPower], out[kPowerShear] + out[kPowerPiston]);
  EXPECT_EQ(out[kWork], 7.0);
  EXPECT_EQ(out[kVy], 0.002);
  EXPECT_EQ(out[kVxTop], 0.5);
  double flat[WallForceSums::kSize];
  s.to_array(flat);
  const WallForceSums back = WallForceSums::from_array(flat);
  EXPECT_EQ(back.bottom_force[1], -18.0);
  EXPECT_EQ(back.top_y, s.top_y);
}

TEST(PressureWallOutputs, TrapezoidWorkIsExactForALinearPower) {
  // P(t) = 2 + 3 t sampled at t = 0, dt, ..., 10 dt: the trapezoid rule is exact
  TrapezoidWork w;
  const double dt = 0.1;
  w.add(2.0, dt, false);  // set-up: starts the rule, adds nothing
  EXPECT_EQ(w.work, 0.0);
  for (int k = 1; k <= 10; ++k) w.add(2.0 + 3.0 * k * dt, dt, true);
  EXPECT_NEAR(w.work, 2.0 * 1.0 + 1.5 * 1.0, 1e-14);
  TrapezoidWork fresh;
  fresh.add(5.0, dt, true);  // no previous power: nothing to integrate yet
  EXPECT_EQ(fresh.work, 0.0);
}
