#include "hertz_history_contact.h"

#include <cmath>

namespace friction {

HertzForcePass hertz_history_force_pass(const HertzContactInput& in, const HertzHistoryParams& p,
                                        double sliding_eps) {
  HertzForcePass out;
  // pair_gran_base.h
  const double delx = in.delta[0], dely = in.delta[1], delz = in.delta[2];
  const double rsq = delx * delx + dely * dely + delz * delz;
  const double radsum = in.radi + in.radj;
  if (!(rsq < radsum * radsum)) return out;
  out.in_contact = true;
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double enx = delx * rinv, eny = dely * rinv, enz = delz * rinv;
  const double meff = in.mi * in.mj / (in.mi + in.mj);

  // surface_model_default.h
  const double vr1 = in.v_i[0] - in.v_j[0];
  const double vr2 = in.v_i[1] - in.v_j[1];
  const double vr3 = in.v_i[2] - in.v_j[2];
  const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
  const double vt1 = vr1 - vn * enx;
  const double vt2 = vr2 - vn * eny;
  const double vt3 = vr3 - vn * enz;
  const double deltan = radsum - r;
  const double cri = in.radi - 0.5 * deltan;
  const double crj = in.radj - 0.5 * deltan;
  const double wr1 = (cri * in.omega_i[0] + crj * in.omega_j[0]) * rinv;
  const double wr2 = (cri * in.omega_i[1] + crj * in.omega_j[1]) * rinv;
  const double wr3 = (cri * in.omega_i[2] + crj * in.omega_j[2]) * rinv;
  const double vtr1 = vt1 - (delz * wr2 - dely * wr3);
  const double vtr2 = vt2 - (delx * wr3 - delz * wr1);
  const double vtr3 = vt3 - (dely * wr1 - delx * wr2);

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
  const double shrmag = std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
  double ft1 = -(kt * shear[0]);
  double ft2 = -(kt * shear[1]);
  double ft3 = -(kt * shear[2]);
  const double ft_shear = kt * shrmag;
  const double ft_friction = p.mu * std::fabs(fn);
  out.sliding = ft_shear >= ft_friction * (1.0 - sliding_eps);
  if (out.sliding) {
    if (ft_shear > ft_friction) {  // LIGGGHTS' own cap; ratio ~ 1 after a rescale
      if (shrmag != 0.0) {
        const double ratio = ft_friction / ft_shear;
        ft1 *= ratio;
        ft2 *= ratio;
        ft3 *= ratio;
      } else {
        ft1 = ft2 = ft3 = 0.0;
      }
    }
  } else {
    ft1 -= gammat * vtr1;
    ft2 -= gammat * vtr2;
    ft3 -= gammat * vtr3;
  }

  // Viscous part as applied; taken directly (not fn - fn_contact) to avoid the
  // cancellation against the much larger elastic part of stiff grains.
  out.fn_viscous = out.force_limited ? -fn_contact : fn_damping;
  out.en[0] = enx;
  out.en[1] = eny;
  out.en[2] = enz;
  out.vtr[0] = vtr1;
  out.vtr[1] = vtr2;
  out.vtr[2] = vtr3;
  out.f_t[0] = ft1;
  out.f_t[1] = ft2;
  out.f_t[2] = ft3;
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
