#include "hertz_history_contact.h"

#include <cmath>

#include "vec3.h"

namespace friction {

HertzForcePass hertz_history_force_pass(const HertzContactInput& in, const HertzHistoryParams& p,
                                        double sliding_eps) {
  HertzForcePass out;
  // pair_gran_base.h
  const double* delta = in.delta;
  const double rsq = dot3(delta, delta);
  const double radsum = in.radi + in.radj;
  if (!(rsq < radsum * radsum)) return out;
  out.in_contact = true;
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  double* en = out.en;
  for (int k = 0; k < 3; ++k) en[k] = delta[k] * rinv;
  const double meff = in.mi * in.mj / (in.mi + in.mj);

  // surface_model_default.h
  double vr[3];
  for (int k = 0; k < 3; ++k) vr[k] = in.v_i[k] - in.v_j[k];
  const double vn = dot3(vr, en);
  const double deltan = radsum - r;
  const double cri = in.radi - 0.5 * deltan;
  const double crj = in.radj - 0.5 * deltan;
  double wr[3], wr_x_delta[3];
  for (int k = 0; k < 3; ++k) wr[k] = (cri * in.omega_i[k] + crj * in.omega_j[k]) * rinv;
  cross3(wr, delta, wr_x_delta);
  // vtr = vt - wr x delta, vt = vr - vn en
  for (int k = 0; k < 3; ++k) out.vtr[k] = (vr[k] - vn * en[k]) - wr_x_delta[k];

  // normal_model_hertz_stiffness.h
  const double reff = in.radi * in.radj / (in.radi + in.radj);
  const double polyhertz = std::sqrt(reff * deltan);
  double kn = polyhertz * p.k_n;
  double kt = polyhertz * p.k_t;
  const double gamman = polyhertz * meff * p.gamma_n;
  const double gammat = p.tangential_damping ? polyhertz * meff * p.gamma_t : 0.0;
  kn /= p.nktv2p;
  kt /= p.nktv2p;
  const double fn_damping = -gamman * vn;
  const double fn_contact = kn * deltan;
  double fn = fn_damping + fn_contact;
  out.force_limited = p.limit_force && fn < 0.0;
  if (out.force_limited) fn = 0.0;

  // tangential_model_history.h, on the stored (post-update) history
  const double* shear = in.shear;
  const double shrmag = std::sqrt(dot3(shear, shear));
  double* ft = out.f_t;
  for (int k = 0; k < 3; ++k) ft[k] = -(kt * shear[k]);
  const double ft_shear = kt * shrmag;
  const double ft_friction = p.mu * std::fabs(fn);
  out.sliding = ft_shear >= ft_friction * (1.0 - sliding_eps);
  if (out.sliding) {
    if (ft_shear > ft_friction) {  // LIGGGHTS' own cap; ratio ~ 1 after a rescale
      if (shrmag != 0.0) {
        const double ratio = ft_friction / ft_shear;
        for (int k = 0; k < 3; ++k) ft[k] *= ratio;
      } else {
        ft[0] = ft[1] = ft[2] = 0.0;
      }
    }
  } else {
    for (int k = 0; k < 3; ++k) ft[k] -= gammat * out.vtr[k];
  }

  // Viscous part as applied; taken directly (not fn - fn_contact) to avoid the
  // cancellation against the much larger elastic part of stiff grains.
  out.fn_viscous = out.force_limited ? -fn_contact : fn_damping;
  out.deltan = deltan;
  out.vn = vn;
  out.kn = kn;
  out.kt = kt;
  out.gamman = gamman;
  out.gammat = gammat;
  out.fn = fn;
  out.fn_elastic = fn_contact;
  return out;
}

}  // namespace friction
