// Layer geometry (src/core/layer_geometry.h) on closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/layer_geometry.h"

using namespace friction;

TEST(LayerGeometry, SphereVolumeAndMeanDiameter) {
  EXPECT_DOUBLE_EQ(sphere_volume(0.5), 4.0 / 3.0 * M_PI * 0.125);
  // N equal spheres of diameter d: the mean diameter is d
  const double d = 1e-3, n = 800;
  EXPECT_NEAR(mean_diameter(n * sphere_volume(d / 2), n), d, 1e-18);
  // equal numbers of diameters 0.8 and 1.2: the volume-equivalent ((0.8^3 + 1.2^3) / 2)^(1/3)
  const double vs = 100 * (sphere_volume(0.4) + sphere_volume(0.6));
  EXPECT_NEAR(mean_diameter(vs, 200), std::cbrt((0.512 + 1.728) / 2), 1e-15);
  EXPECT_EQ(mean_diameter(0.0, 10), 0.0);
  EXPECT_EQ(mean_diameter(1.0, 0.0), 0.0);
}

TEST(LayerGeometry, BranchFraction) {
  EXPECT_DOUBLE_EQ(branch_fraction(0.0, 1.0, 0.25, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(branch_fraction(1.0, 0.0, 0.25, 0.5), 0.25);  // order of the ends does not matter
  EXPECT_DOUBLE_EQ(branch_fraction(0.0, 1.0, -1.0, 2.0), 1.0);    // wholly inside
  EXPECT_DOUBLE_EQ(branch_fraction(0.0, 1.0, 2.0, 3.0), 0.0);     // outside
  EXPECT_DOUBLE_EQ(branch_fraction(0.0, 1.0, 0.5, 3.0), 0.5);     // half out at the top
  // a horizontal branch vector counts wholly where it lies (edges included)
  EXPECT_DOUBLE_EQ(branch_fraction(0.3, 0.3, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branch_fraction(1.0, 1.0, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branch_fraction(1.5, 1.5, 0.0, 1.0), 0.0);
}

TEST(LayerGeometry, InnerSlab) {
  const Interval layer{0.0, 20.0};
  const Interval s = inner_slab(layer, 1.0, true);
  EXPECT_DOUBLE_EQ(s.lo, 1.0);
  EXPECT_DOUBLE_EQ(s.hi, 19.0);
  EXPECT_DOUBLE_EQ(inner_slab(layer, 1.0, false).length(), 20.0);  // no walls: the whole layer
  EXPECT_DOUBLE_EQ(inner_slab({0.0, 3.0}, 1.0, true).length(), 3.0);  // h <= 3 d: the whole layer
  EXPECT_DOUBLE_EQ(inner_slab({0.0, 3.5}, 1.0, true).length(), 1.5);
}

TEST(LayerGeometry, WallBoundTouchedThenDetached) {
  double offset = 0.0;
  // 4 wall grains at mean height 10 moving at 2; 3 contacts with wall grains at y 9.5, 9.6, 9.7
  const WallSums grains{4.0, 40.0, 8.0}, contacts{3.0, 28.8, 6.0};
  const WallBound a = wall_bound(contacts, grains, offset);
  EXPECT_TRUE(a.touched);
  EXPECT_NEAR(a.y, 9.6, 1e-14);
  EXPECT_DOUBLE_EQ(a.vx, 2.0);
  EXPECT_NEAR(offset, -0.4, 1e-14);
  // the wall moved up rigidly by 1 and touches nothing: its bound moves with it
  const WallBound b = wall_bound(WallSums{}, WallSums{4.0, 44.0, 8.0}, offset);
  EXPECT_FALSE(b.touched);
  EXPECT_NEAR(b.y, 10.6, 1e-14);
  EXPECT_DOUBLE_EQ(b.vx, 2.0);
  // never touched: the grains' mean height
  double fresh = 0.0;
  EXPECT_DOUBLE_EQ(wall_bound(WallSums{}, grains, fresh).y, 10.0);
}

TEST(LayerGeometry, BinGridIndexClamps) {
  const BinGrid g{0.0, 10.0, 5};
  EXPECT_DOUBLE_EQ(g.width(), 2.0);
  EXPECT_EQ(g.index(0.0), 0);
  EXPECT_EQ(g.index(1.999), 0);
  EXPECT_EQ(g.index(2.0), 1);
  EXPECT_EQ(g.index(9.999), 4);
  EXPECT_EQ(g.index(10.0), 4);   // the top edge belongs to the last bin
  EXPECT_EQ(g.index(-3.0), 0);   // outside: the end bins
  EXPECT_EQ(g.index(42.0), 4);
  EXPECT_EQ(g.index(std::nan("")), 0);
  EXPECT_DOUBLE_EQ(g.centre(2), 5.0);
}

TEST(LayerGeometry, BinsOfDiameter) {
  EXPECT_EQ(bins_of_diameter(20.4, 1.0), 20);
  EXPECT_EQ(bins_of_diameter(20.6, 1.0), 21);
  EXPECT_EQ(bins_of_diameter(0.3, 1.0), 1);
  EXPECT_EQ(bins_of_diameter(0.0, 1.0), 1);
  EXPECT_EQ(bins_of_diameter(5.0, 0.0), 1);
}

TEST(LayerGeometry, BinFractionsAddUpToTheFractionInside) {
  const BinGrid g{0.0, 10.0, 5};
  for (const auto& seg : std::vector<std::pair<double, double>>{{0.5, 7.3}, {7.3, 0.5}, {-2, 3}, {9, 12}, {1, 1.5}}) {
    double total = 0.0;
    std::vector<double> per(5, 0.0);
    for_each_bin_fraction(g, seg.first, seg.second, [&](int b, double w) {
      per[b] += w;
      total += w;
    });
    EXPECT_NEAR(total, branch_fraction(seg.first, seg.second, 0.0, 10.0), 1e-15);
    for (int b = 0; b < 5; ++b)  // each bin's share is the fraction inside that bin
      EXPECT_NEAR(per[b], branch_fraction(seg.first, seg.second, 2.0 * b, 2.0 * b + 2.0), 1e-15);
  }
  int calls = 0;
  for_each_bin_fraction(g, 4.0, 4.0, [&](int b, double w) {
    EXPECT_EQ(b, 2);
    EXPECT_EQ(w, 1.0);
    ++calls;
  });
  EXPECT_EQ(calls, 1);
  for_each_bin_fraction(g, 11.0, 11.0, [&](int, double) { ++calls; });  // outside: nothing
  EXPECT_EQ(calls, 1);
}
