#include "lammps_hertz_history.h"

#include <cmath>
#include <cstring>

#include "arg_error.h"

namespace friction {

LammpsHertzHistoryParams lammps_params_from_restart_settings(const void* bytes, std::size_t size) {
  if (size != kLammpsRestartSettingsSize)
    throw ArgError("pair_style", "unexpected restart settings of " + std::to_string(size) + " bytes (expected " +
                                     std::to_string(kLammpsRestartSettingsSize) +
                                     ": kn kt gamman gammat xmu dampflag of gran/hertz/history)");
  double d[5];
  int dampflag = 0;
  std::memcpy(d, bytes, sizeof d);
  std::memcpy(&dampflag, static_cast<const char*>(bytes) + sizeof d, sizeof dampflag);
  LammpsHertzHistoryParams p;
  p.kn = d[0];
  p.kt = d[1];
  p.gamman = d[2];
  p.gammat = d[3];
  p.xmu = d[4];
  p.dampflag = dampflag;
  return p;
}

ContactForcePass lammps_hertz_history_force_pass(const ContactInput& in, const LammpsHertzHistoryParams& p,
                                               double sliding_eps) {
  ContactForcePass out;
  const double* d = in.delta;
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double radsum = in.radi + in.radj;
  if (rsq >= radsum * radsum) return out;
  out.in_contact = true;
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / rsq;

  // relative velocity, its normal and tangential parts
  double vr[3], vt[3], wr[3];
  for (int k = 0; k < 3; ++k) vr[k] = in.v_i[k] - in.v_j[k];
  const double vnnr = vr[0] * d[0] + vr[1] * d[1] + vr[2] * d[2];
  for (int k = 0; k < 3; ++k) {
    vt[k] = vr[k] - d[k] * vnnr * rsqinv;
    wr[k] = (in.radi * in.omega_i[k] + in.radj * in.omega_j[k]) * rinv;
  }
  const double meff = in.mi * in.mj / (in.mi + in.mj);

  // normal force: Hertz spring and viscous damping, both times polyhertz
  const double deltan = radsum - r;
  const double damp = meff * p.gamman * vnnr * rsqinv;
  const double polyhertz = std::sqrt(deltan * in.radi * in.radj / radsum);
  double ccel = (p.kn * deltan * rinv - damp) * polyhertz;
  out.force_limited = p.limit_damping && ccel < 0.0;
  if (out.force_limited) ccel = 0.0;

  // contact-point velocity: vt - wr x delta
  const double vtr[3] = {vt[0] - (d[2] * wr[1] - d[1] * wr[2]), vt[1] - (d[0] * wr[2] - d[2] * wr[0]),
                         vt[2] - (d[1] * wr[0] - d[0] * wr[1])};

  // tangential force on the stored history: spring and damping, capped together
  const double* s = in.shear;
  double ft[3];
  for (int k = 0; k < 3; ++k) ft[k] = -polyhertz * (p.kt * s[k] + meff * p.gammat * vtr[k]);
  const double ft_mag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  const double cap = p.xmu * std::fabs(ccel * r);
  out.sliding = ft_mag >= cap * (1.0 - sliding_eps);
  if (out.sliding && ft_mag > cap) {  // LAMMPS' own rescale; ratio ~ 1 after one
    const bool history = s[0] != 0.0 || s[1] != 0.0 || s[2] != 0.0;
    const double ratio = history ? cap / ft_mag : 0.0;
    for (int k = 0; k < 3; ++k) ft[k] *= ratio;
  }

  for (int k = 0; k < 3; ++k) {
    out.en[k] = d[k] * rinv;
    out.vtr[k] = vtr[k];
    out.f_t[k] = ft[k];
  }
  out.deltan = deltan;
  out.vn = vnnr * rinv;
  out.kn = polyhertz * p.kn;
  out.kt = polyhertz * p.kt;
  out.gamman = polyhertz * meff * p.gamman;
  out.gammat = polyhertz * meff * p.gammat;
  out.fn = ccel * r;
  out.fn_elastic = out.kn * deltan;
  // the viscous part as applied (not fn - fn_elastic: no cancellation)
  out.fn_viscous = out.force_limited ? -out.fn_elastic : -damp * polyhertz * r;
  return out;
}

ContactForces lammps_contact_forces(const ContactInput& in, const ContactForcePass& c) {
  ContactForces f = contact_forces(in, c);
  f.cri = in.radi;
  f.crj = in.radj;
  return f;
}

ContactRates lammps_rates_at_force_pass(const ContactInput& in, const ContactForcePass& c) {
  if (!c.in_contact) return ContactRates();
  return contact_rates(lammps_contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
}

}  // namespace friction
