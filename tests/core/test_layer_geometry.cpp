#include <gtest/gtest.h>

#include <cmath>

#include "core/layer_geometry.h"

using friction::sphere_volume_in_slab;

TEST(LayerGeometry, WholeHalfAndCap) {
  const double r = 0.7, whole = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(sphere_volume_in_slab(2.0, r, 0.0, 5.0), whole, 1e-14);
  EXPECT_NEAR(sphere_volume_in_slab(2.0, r, 2.0, 5.0), 0.5 * whole, 1e-14);
  EXPECT_NEAR(sphere_volume_in_slab(2.0, r, -1.0, 2.0), 0.5 * whole, 1e-14);
  EXPECT_EQ(sphere_volume_in_slab(2.0, r, 3.0, 5.0), 0.0);
  // cap of height h: pi h^2 (3r - h) / 3
  const double h = 0.2;
  EXPECT_NEAR(sphere_volume_in_slab(2.0, r, 2.0 + r - h, 9.0), M_PI * h * h * (3 * r - h) / 3, 1e-14);
  // a slab |t - y| < s through the centre: pi (2 r^2 s - 2 s^3 / 3)
  const double s = 1e-4;
  EXPECT_NEAR(sphere_volume_in_slab(0.0, r, -s, s), M_PI * (2 * r * r * s - 2 * s * s * s / 3), 1e-19);
}
