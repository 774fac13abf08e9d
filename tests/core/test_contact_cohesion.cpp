// The cohesion models (contact_cohesion.h) against closed forms that are not
// LIGGGHTS' arithmetic: sjkr's force is k times the area of the circle in which
// the two spheres' surfaces cross (from the chord geometry, pi a^2 with
// a^2 = ri^2 - x^2, x = (r^2 + ri^2 - rj^2) / 2r), its energy the integral of
// that area over the approach (antiderivative in r below); sjkr2's force and
// energy are linear and quadratic in the overlap. Then their place in a
// contact: the force on i, the Coulomb cap with tangential_reduce.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.h"
#include "core/contact_power.h"

using namespace friction;

namespace {
constexpr double kPi = 3.14159265358979323846;
// pi a^2 of the crossing circle of spheres ri, rj at distance r
double lens_area(double r, double ri, double rj) {
  const double x = (r * r + ri * ri - rj * rj) / (2 * r);
  return kPi * (ri * ri - x * x);
}
// int lens_area dr = pi [ri^2 r - r^3/12 - c r/2 + c^2/(4r)], c = ri^2 - rj^2
double lens_antiderivative(double r, double ri, double rj) {
  const double c = ri * ri - rj * rj;
  return kPi * (ri * ri * r - r * r * r / 12 - c * r / 2 + c * c / (4 * r));
}
}  // namespace

TEST(CohesionModels, Names) {
  for (CohesionLaw l : {CohesionLaw::kOff, CohesionLaw::kSjkr, CohesionLaw::kSjkr2}) {
    CohesionLaw back = CohesionLaw::kOff;
    ASSERT_TRUE(cohesion_law_from_name(cohesion_law_name(l), &back));
    EXPECT_EQ(back, l);
  }
  CohesionLaw none;
  EXPECT_FALSE(cohesion_law_from_name("easo/capillary/viscous", &none));  // refused by name
  EXPECT_FALSE(cohesion_law_from_name("washino/capillary/viscous", &none));
}

TEST(CohesionModels, SjkrPairIsKTimesTheCrossingCirclesArea) {
  const double k = 3000.0;
  for (double rj : {0.0005, 0.0011, 0.0002}) {
    const double ri = 0.0005;
    for (double d : {1e-9, 1e-6, 2e-5, 1e-4}) {
      const double r = ri + rj - d;
      const CohesionForce f = sjkr_pair(r, ri, rj, k);
      // both forms take r - ri - rj (or ri^2 - x^2) as a difference: their
      // condition number is ~ (ri + rj) / d, so the tolerance is 8 eps of it
      const double cond = (ri + rj) / d;
      EXPECT_NEAR(f.fn, -k * lens_area(r, ri, rj), 8e-16 * cond * k * lens_area(r, ri, rj)) << rj << " " << d;
      const double u = -k * (lens_antiderivative(ri + rj, ri, rj) - lens_antiderivative(r, ri, rj));
      // the antiderivative's two terms cancel to ~ (d/r)^2 of their size:
      // compare at 8 eps of that size, plus the quadrature's error, < 1e-12 of
      // U up to an overlap of half the smaller grain (d = 1e-4, rj = 2e-4)
      const double scale = 8e-16 * k * std::fabs(lens_antiderivative(r, ri, rj)) + 1e-12 * std::fabs(u);
      EXPECT_NEAR(f.energy, u, scale) << rj << " " << d;
      EXPECT_LT(f.fn, 0.0);
      EXPECT_LT(f.energy, 0.0);
    }
  }
}

TEST(CohesionModels, EveryModelsForceIsMinusTheSlopeOfItsEnergy) {
  // F along en (the outward normal of j at i) = -dU/dr: central differences
  const double k = 3000.0, ri = 0.0005, rj = 0.0008;
  for (double d : {5e-6, 4e-5}) {
    const double r = ri + rj - d, h = 1e-3 * d;
    const CohesionForce pair[3] = {sjkr_pair(r, ri, rj, k), sjkr_pair(r + h, ri, rj, k), sjkr_pair(r - h, ri, rj, k)};
    EXPECT_NEAR(pair[0].fn, -(pair[1].energy - pair[2].energy) / (2 * h), 1e-6 * std::fabs(pair[0].fn));
    const CohesionForce pair2[3] = {sjkr2_pair(r, ri, rj, k), sjkr2_pair(r + h, ri, rj, k),
                                    sjkr2_pair(r - h, ri, rj, k)};
    EXPECT_NEAR(pair2[0].fn, -(pair2[1].energy - pair2[2].energy) / (2 * h), 1e-9 * std::fabs(pair2[0].fn));
    const double rw = ri - d;  // a grain at distance rw from a wall
    const CohesionForce wall[3] = {sjkr_wall(rw, ri, k), sjkr_wall(rw + h, ri, k), sjkr_wall(rw - h, ri, k)};
    EXPECT_NEAR(wall[0].fn, -(wall[1].energy - wall[2].energy) / (2 * h), 1e-6 * std::fabs(wall[0].fn));
    const CohesionForce wall2[3] = {sjkr2_wall(rw, ri, k), sjkr2_wall(rw + h, ri, k), sjkr2_wall(rw - h, ri, k)};
    EXPECT_NEAR(wall2[0].fn, -(wall2[1].energy - wall2[2].energy) / (2 * h), 1e-9 * std::fabs(wall2[0].fn));
  }
}

TEST(CohesionModels, WallsAreTheCircleOfThePlaneAndSjkr2IsLinear) {
  const double k = 3000.0, ri = 0.0005, d = 2e-5, rw = ri - d;
  // the plane at distance rw cuts the sphere in a circle of radius^2 ri^2 - rw^2
  EXPECT_NEAR(sjkr_wall(rw, ri, k).fn, -k * kPi * (ri * ri - rw * rw), 1e-13 * k * kPi * ri * ri);
  // int_rw^ri pi (ri^2 - s^2) ds
  const double u = -k * kPi * (ri * ri * (ri - rw) - (ri * ri * ri - rw * rw * rw) / 3);
  EXPECT_NEAR(sjkr_wall(rw, ri, k).energy, u, 1e-9 * std::fabs(u));
  const double rj = 0.0008, reff2 = 2 * ri * rj / (ri + rj);
  EXPECT_NEAR(sjkr2_pair(ri + rj - d, ri, rj, k).fn, -k * 2 * kPi * reff2 * d, 1e-9 * k * reff2 * d);
  EXPECT_NEAR(sjkr2_wall(rw, ri, k).energy, -k * kPi * ri * d * d, 1e-9 * k * ri * d * d);
}

TEST(CohesionModels, AContactCarriesTheForceAndTangentialReduceLowersTheCap) {
  ContactInput in;
  in.delta[0] = 0.00099;  // two 1 mm grains, 10 um overlap, along x
  in.radi = in.radj = 0.0005;
  in.mi = in.mj = 1.3e-6;
  in.v_i[1] = 0.5;     // sliding along y
  in.shear[1] = 1e-3;  // a history far past the cap
  ContactLaw p;
  p.k_n = 1e9;
  p.k_t = 5e8;
  p.mu = 0.3;
  p.cohesion = CohesionLaw::kSjkr;
  p.cohesion_k = 3e8;  // large enough to matter against kn deltan = 1e4
  const CohesionForce coh = sjkr_pair(0.00099, 0.0005, 0.0005, p.cohesion_k);
  double caps[2];
  for (bool reduce : {false, true}) {
    p.tangential_reduce = reduce;
    const ContactForcePass c = contact_force_pass(in, p);
    ASSERT_TRUE(c.in_contact && c.sliding);
    EXPECT_EQ(c.fn_cohesion, coh.fn);
    EXPECT_EQ(c.cohesion_energy, coh.energy);
    // LIGGGHTS' cap: mu |Fn|, Fn with the cohesion's force when tangential_reduce is on
    const double cap = p.mu * std::fabs(c.fn + (reduce ? coh.fn : 0.0));
    EXPECT_NEAR(std::hypot(c.f_t[1], c.f_t[2]), cap, 1e-12 * cap) << reduce;
    caps[reduce] = cap;
    double f[3];
    total_force(c, f);
    EXPECT_NEAR(f[0], c.fn + coh.fn, 1e-12 * c.fn);  // en = +x
  }
  EXPECT_GT(std::fabs(caps[1] / caps[0] - 1), 0.1);  // the setting matters here
  p.cohesion = CohesionLaw::kOff;
  const ContactForcePass none = contact_force_pass(in, p);
  EXPECT_EQ(none.fn_cohesion, 0.0);
  EXPECT_EQ(none.cohesion_energy, 0.0);
}
