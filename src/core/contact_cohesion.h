// The cohesion models of LIGGGHTS 3.8's `pair_style gran ... cohesion C`
// (and `fix wall/gran ... cohesion C`), re-evaluated after the force pass:
// the attractive normal force of a contact and its potential energy.
// Stateless, engine-independent (no LIGGGHTS headers).
//
// Both models (cohesion_model_sjkr.h, cohesion_model_sjkr2.h) add, while the
// grains overlap, a normal force
//   F_coh = -k A          (along en, on i; < 0: attractive)  [force]
// with k the type pair's cohesionEnergyDensity [energy/volume] and A a contact
// area that depends on the grains' distance r alone:
//   sjkr,  two grains   A = -pi/4 (r-ri-rj)(r+ri-rj)(r-ri+rj)(r+ri+rj) / r^2
//                         = pi/4 d (2ri-d)(2rj-d)(2ri+2rj-d) / r^2   (d = ri+rj-r)
//   sjkr,  a wall       A = pi (ri^2 - r^2) = pi d (2ri - d)          (d = ri-r)
//   sjkr2, two grains   A = 2 pi (2 ri rj / (ri+rj)) d
//   sjkr2, a wall       A = 2 pi ri d
// (a wall's area_ratio, 1 for the walls counted here, is left out). The force
// is conservative: its potential, 0 at separation (d = 0), is
//   U(d) = -k int_0^d A(d') dd'  (< 0)    [energy]
// so F_coh = -dU/dr: an undamped cohesive contact returns U on separation.
// With the model's setting tangential_reduce on, LIGGGHTS adds F_coh to the
// normal force the tangential (and rolling) model's Coulomb cap reads.
#pragma once

#include <cmath>

namespace friction {

// "off", "sjkr", "sjkr2": LIGGGHTS' model names. The capillary models
// (easo/capillary/viscous, washino/capillary/viscous) are not modelled.
enum class CohesionLaw { kOff, kSjkr, kSjkr2 };
const char* cohesion_law_name(CohesionLaw law);
bool cohesion_law_from_name(const char* name, CohesionLaw* law);

struct CohesionForce {
  double fn = 0.0;      // F_coh along en, on i [force]; <= 0
  double energy = 0.0;  // U [energy]; <= 0
};

namespace detail {
inline constexpr double kPi = 3.14159265358979323846;
// sjkr's two-grain area at overlap d: pi/4 d (2ri-d)(2rj-d)(2ri+2rj-d) / r^2
inline double sjkr_pair_area(double d, double ri, double rj) {
  const double r = ri + rj - d;
  return kPi / 4 * d * (2 * ri - d) * (2 * rj - d) * (2 * ri + 2 * rj - d) / (r * r);
}
}  // namespace detail

// Two grains at distance r (radii ri, rj), k = cohesionEnergyDensity.
// The force in LIGGGHTS' arithmetic; U by 5-point Gauss-Legendre quadrature of
// the area over [0, d] (the integrand is a polynomial over r^2, smooth on the
// interval: the rule's error is ~ (d / r)^10 of U, below round-off for any
// overlap a granular contact reaches).
inline CohesionForce sjkr_pair(double r, double ri, double rj, double k) {
  CohesionForce out;
  const double area = -detail::kPi / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / (r * r);
  out.fn = -k * area;
  const double d = ri + rj - r;
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  double integral = 0.0;
  for (int q = 0; q < 5; ++q) integral += w[q] * detail::sjkr_pair_area(0.5 * d * (1.0 + x[q]), ri, rj);
  out.energy = -k * 0.5 * d * integral;
  return out;
}
// A grain (radius ri) at distance r from a wall.
inline CohesionForce sjkr_wall(double r, double ri, double k) {
  CohesionForce out;
  out.fn = -k * ((ri * ri - r * r) * detail::kPi);
  const double d = ri - r;
  out.energy = -k * detail::kPi * (ri * d * d - d * d * d / 3.0);
  return out;
}
inline CohesionForce sjkr2_pair(double r, double ri, double rj, double k) {
  CohesionForce out;
  const double reff2 = 2. * ri * rj / (ri + rj);
  out.fn = -k * (detail::kPi * 2. * reff2 * (ri + rj - r));
  const double d = ri + rj - r;
  out.energy = -k * detail::kPi * reff2 * d * d;
  return out;
}
inline CohesionForce sjkr2_wall(double r, double ri, double k) {
  CohesionForce out;
  out.fn = -k * (detail::kPi * 2. * ri * (ri - r));
  const double d = ri - r;
  out.energy = -k * detail::kPi * ri * d * d;
  return out;
}

}  // namespace friction
