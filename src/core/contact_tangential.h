// The tangential contact laws of LIGGGHTS 3.8's `pair_style gran ... tangential
// ...`, re-evaluated after the force pass: the tangential force on i and whether
// the contact slides, from the normal model's kt, gammat and normal force Fn.
// Stateless, engine-independent (no LIGGGHTS headers).
#pragma once

#include <cmath>

namespace friction {

enum class TangentialLaw { kHistory, kNoHistory };

// "history", "no_history": LIGGGHTS' model names.
const char* tangential_law_name(TangentialLaw law);
bool tangential_law_from_name(const char* name, TangentialLaw* law);

// Relative tolerance of the after-the-fact sliding test of `history`. A
// rescaled history sits at kt|shear| / (mu|Fn|) = 1 within a few ulp (~1e-16),
// far inside the band. A sticking contact has kt|shear| <= mu|Fn|; it is
// misread as sliding only if the ratio, a continuous function of the state,
// falls in [1-eps, 1]: a band of probability O(eps) that shrinks to the
// measure-zero set {ratio = 1} as eps -> 0. With tangential damping off, Ft
// is the same in both readings there; only the Gamma_s bookkeeping changes.
constexpr double kSlidingEps = 1e-9;

// history (tangential_model_history.h), on the history `shear` LIGGGHTS stored
// after this step's increment (vtr dt), projection onto the tangent plane and
// Coulomb rescaling (shear = -Ft/kt):
//   Ft = -kt shear; if kt|shear| > mu|Fn|: Ft *= mu|Fn| / (kt|shear|)   (sliding)
//                   else                    Ft -= gammat vtr            (sticking)
// The rescaling makes kt|shear| = mu|Fn| to round-off, so the test is
// ambiguous afterwards; sliding is detected as kt|shear| >= mu|Fn| (1 - eps).
// The cap is re-applied in the sliding branch, which is idempotent after a
// rescale (ratio = 1 to round-off) and reproduces LIGGGHTS when the history was
// not updated (shearupdate = 0, e.g. the setup pass). Returns `sliding`.
inline bool history_tangential_force(const double shear[3], const double vtr[3], double kt, double gammat,
                                     double mu, double fn, double sliding_eps, double ft[3]) {
  const double shrmag = std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
  ft[0] = -(kt * shear[0]);
  ft[1] = -(kt * shear[1]);
  ft[2] = -(kt * shear[2]);
  const double ft_shear = kt * shrmag;
  const double ft_friction = mu * std::fabs(fn);
  const bool sliding = ft_shear >= ft_friction * (1.0 - sliding_eps);
  if (sliding) {
    if (ft_shear > ft_friction) {  // LIGGGHTS' own cap; ratio ~ 1 after a rescale
      if (shrmag != 0.0) {
        const double ratio = ft_friction / ft_shear;
        ft[0] *= ratio;
        ft[1] *= ratio;
        ft[2] *= ratio;
      } else {
        ft[0] = ft[1] = ft[2] = 0.0;
      }
    }
  } else {
    ft[0] -= gammat * vtr[0];
    ft[1] -= gammat * vtr[1];
    ft[2] -= gammat * vtr[2];
  }
  return sliding;
}

// no_history (tangential_model_no_history.h): a viscous tangential force capped
// by Coulomb, from the current contact-point velocity alone:
//   gamma = mu|Fn| / |vtr| if mu|Fn| < gammat |vtr| (sliding), else gammat (sticking);
//   Ft = -gamma vtr.
// With tangential damping off (gammat = 0) there is no tangential force.
// Returns `sliding`.
inline bool no_history_tangential_force(const double vtr[3], double gammat, double mu, double fn, double ft[3]) {
  const double vrel = std::sqrt(vtr[0] * vtr[0] + vtr[1] * vtr[1] + vtr[2] * vtr[2]);
  const double ft_friction = mu * std::fabs(fn);
  const bool sliding = ft_friction < gammat * vrel;
  const double gamma = sliding ? ft_friction / vrel : gammat;
  ft[0] = -gamma * vtr[0];
  ft[1] = -gamma * vtr[1];
  ft[2] = -gamma * vtr[2];
  return sliding;
}

}  // namespace friction
