// Kinetic stress (src/core/kinetic_stress.h) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kinetic_stress.h"

using namespace friction;

TEST(KineticStress, RigidTranslationHasNone) {
  MomentumSums s;
  const double v[3] = {3.0, -1.0, 0.5};
  s.add(2.0, v);
  s.add(5.0, v);
  double out[kNumSym];
  fluctuation_sums(s, s, out);
  for (double x : out) EXPECT_NEAR(x, 0.0, 1e-13);
}

TEST(KineticStress, TwoGrainsAboutTheirMean) {
  // masses m at u + w and u - w: sum m v' v' = 2 m w w, whatever the mean u
  MomentumSums s;
  const double m = 1.5, u[3] = {10.0, 2.0, -4.0}, w[3] = {0.3, -0.2, 0.1};
  const double a[3] = {u[0] + w[0], u[1] + w[1], u[2] + w[2]}, b[3] = {u[0] - w[0], u[1] - w[1], u[2] - w[2]};
  s.add(m, a);
  s.add(m, b);
  double out[kNumSym];
  fluctuation_sums(s, s, out);
  EXPECT_NEAR(out[kXX], 2 * m * w[0] * w[0], 1e-12);
  EXPECT_NEAR(out[kYY], 2 * m * w[1] * w[1], 1e-12);
  EXPECT_NEAR(out[kZZ], 2 * m * w[2] * w[2], 1e-12);
  EXPECT_NEAR(out[kXY], 2 * m * w[0] * w[1], 1e-12);
  EXPECT_NEAR(out[kXZ], 2 * m * w[0] * w[2], 1e-12);
  EXPECT_NEAR(out[kYZ], 2 * m * w[1] * w[2], 1e-12);
}

TEST(KineticStress, PartOfABinUsesTheBinsMean) {
  // bin: grains at vx = 1 and 3 (mean 2, equal masses); part: the first only -> m (1 - 2)^2
  MomentumSums bin, part;
  const double v1[3] = {1.0, 0.0, 0.0}, v3[3] = {3.0, 0.0, 0.0};
  bin.add(2.0, v1);
  bin.add(2.0, v3);
  part.add(2.0, v1);
  double out[kNumSym];
  fluctuation_sums(part, bin, out);
  EXPECT_NEAR(out[kXX], 2.0, 1e-14);
  // an empty bin or part gives zeros
  fluctuation_sums(MomentumSums(), bin, out);
  for (double x : out) EXPECT_EQ(x, 0.0);
  fluctuation_sums(part, MomentumSums(), out);
  for (double x : out) EXPECT_EQ(x, 0.0);
}

TEST(KineticStress, ShearProfileSubtractedBinByBin) {
  // a step-wise shear profile u_x(bin) plus random fluctuations of known
  // covariance: subtracting each bin's mean leaves exactly the noise's own
  // fluctuation sums, and their mean is the noise covariance
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  const int nbins = 10, per = 400;
  const double g = 2.0, m = 1e-3;  // mean flow up to 20x the fluctuations (the sums cancel it: round-off grows as (u/v')^2)
  double expect_xy = 0.0, got_xy = 0.0, got_xx_lab = 0.0;
  for (int b = 0; b < nbins; ++b) {
    MomentumSums bin, noise_only;
    const double ux = g * (b + 0.5);
    for (int k = 0; k < per; ++k) {
      const double dx = noise(rng), dy = 0.5 * dx + noise(rng);  // correlated: <dx dy> = 0.5 * 0.01
      const double v[3] = {ux + dx, dy, 0.0}, n[3] = {dx, dy, 0.0};
      bin.add(m, v);
      noise_only.add(m, n);
      got_xx_lab += m * v[0] * v[0];
    }
    double a[kNumSym], c[kNumSym];
    fluctuation_sums(bin, bin, a);
    fluctuation_sums(noise_only, noise_only, c);
    EXPECT_NEAR(a[kXY], c[kXY], 1e-9 * std::fabs(c[kXX]));
    EXPECT_NEAR(a[kXX], c[kXX], 1e-9 * c[kXX]);
    got_xy += a[kXY];
    expect_xy += m * per * 0.5 * 0.01;
  }
  EXPECT_NEAR(got_xy / expect_xy, 1.0, 0.1);  // statistical: 4000 samples, ~5 % scatter
  EXPECT_GT(got_xx_lab, 100 * got_xy);        // the lab-frame sum is dominated by the profile
}

TEST(KineticStress, ArrayRoundTripAndTensor) {
  MomentumSums s;
  const double v[3] = {1.0, 2.0, 3.0};
  s.add(2.0, v);
  double buf[MomentumSums::kSize];
  s.to_array(buf);
  const MomentumSums r = MomentumSums::from_array(buf);
  EXPECT_EQ(r.m, 2.0);
  EXPECT_EQ(r.p[2], 6.0);
  EXPECT_EQ(r.s[kYZ], 12.0);
  double t[3][3];
  symmetric_tensor(r.s, 2.0, t);
  EXPECT_EQ(t[1][2], 6.0);
  EXPECT_EQ(t[2][1], 6.0);
  EXPECT_EQ(t[0][0], 1.0);
  symmetric_tensor(r.s, 0.0, t);
  EXPECT_EQ(t[0][0], 0.0);
  EXPECT_DOUBLE_EQ(grain_kinetic_energy(2.0, 0.5, v, v), 0.5 * 2 * 14 + 0.5 * 0.4 * 2 * 0.25 * 14);
}
