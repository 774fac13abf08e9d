#include "lammps_gran_classic.h"

#include <cmath>
#include <cstring>


namespace friction {

const char* lammps_gran_pair_style_name(LammpsGranStyle style) {
  switch (style) {
    case LammpsGranStyle::kHooke: return "gran/hooke";
    case LammpsGranStyle::kHookeHistory: return "gran/hooke/history";
    case LammpsGranStyle::kHertzHistory: return "gran/hertz/history";
  }
  return "?";
}

bool lammps_gran_style_from_pair_style(const char* name, LammpsGranStyle* style) {
  for (LammpsGranStyle s : {LammpsGranStyle::kHooke, LammpsGranStyle::kHookeHistory, LammpsGranStyle::kHertzHistory})
    if (std::strcmp(name, lammps_gran_pair_style_name(s)) == 0) {
      *style = s;
      return true;
    }
  return false;
}

namespace {

// The law on one contact in LAMMPS' variables and order: d = delta, rsq =
// |d|^2, deltan the overlap, poly the Hertz factor (1 for Hooke), vr the
// relative velocity, spin rad_i w_i + rad_j w_j, s the stored history.
ContactForcePass classic_kernel(const double d[3], double rsq, double deltan, double poly, double meff,
                                const double vr[3], const double spin[3], const double s[3],
                                const LammpsGranParams& p, double sliding_eps) {
  ContactForcePass out;
  out.in_contact = true;
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / rsq;
  const double wr[3] = {spin[0] * rinv, spin[1] * rinv, spin[2] * rinv};
  const double vnnr = vr[0] * d[0] + vr[1] * d[1] + vr[2] * d[2];
  double vt[3];
  for (int k = 0; k < 3; ++k) vt[k] = vr[k] - d[k] * vnnr * rsqinv;

  // normal force: spring and viscous damping, both times poly
  const double damp = meff * p.gamman * vnnr * rsqinv;
  double ccel = (p.kn * deltan * rinv - damp) * poly;
  out.force_limited = p.limit_damping && ccel < 0.0;
  if (out.force_limited) ccel = 0.0;

  // contact-point velocity: vt - wr x delta
  const double vtr[3] = {vt[0] - (d[2] * wr[1] - d[1] * wr[2]), vt[1] - (d[0] * wr[2] - d[2] * wr[0]),
                         vt[2] - (d[1] * wr[0] - d[0] * wr[1])};
  const double cap = p.xmu * std::fabs(ccel * r);
  double ft[3];
  if (p.history()) {
    // spring and damping on the stored history, capped together
    for (int k = 0; k < 3; ++k) ft[k] = -poly * (p.kt * s[k] + meff * p.gammat * vtr[k]);
    const double ft_mag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
    out.sliding = ft_mag >= cap * (1.0 - sliding_eps);
    if (out.sliding && ft_mag > cap) {  // LAMMPS' own rescale; ratio ~ 1 after one
      const bool history = s[0] != 0.0 || s[1] != 0.0 || s[2] != 0.0;
      const double ratio = history ? cap / ft_mag : 0.0;
      for (int k = 0; k < 3; ++k) ft[k] *= ratio;
    }
  } else {
    // gran/hooke: the damping alone, its magnitude capped
    const double vrel = std::sqrt(vtr[0] * vtr[0] + vtr[1] * vtr[1] + vtr[2] * vtr[2]);
    const double fs = meff * p.gammat * vrel;
    out.sliding = fs > cap;
    const double scale = vrel != 0.0 ? std::fmin(cap, fs) / vrel : 0.0;
    for (int k = 0; k < 3; ++k) ft[k] = -scale * vtr[k];
  }

  for (int k = 0; k < 3; ++k) {
    out.en[k] = d[k] * rinv;
    out.vtr[k] = vtr[k];
    out.f_t[k] = ft[k];
  }
  out.deltan = deltan;
  out.vn = vnnr * rinv;
  out.kn = poly * p.kn;
  out.kt = p.history() ? poly * p.kt : 0.0;  // gran/hooke has no spring: all of a sticking force is damping
  out.gamman = poly * meff * p.gamman;
  out.gammat = poly * meff * p.gammat;
  out.fn = ccel * r;
  out.fn_elastic = out.kn * deltan;
  // the viscous part as applied (not fn - fn_elastic: no cancellation)
  out.fn_viscous = out.force_limited ? -out.fn_elastic : -damp * poly * r;
  return out;
}

}  // namespace

ContactForcePass lammps_gran_force_pass(const ContactInput& in, const LammpsGranParams& p, LammpsFrozen frozen,
                                        double sliding_eps) {
  const double* d = in.delta;
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double radsum = in.radi + in.radj;
  if (rsq >= radsum * radsum) return ContactForcePass();
  double vr[3], spin[3];
  for (int k = 0; k < 3; ++k) {
    vr[k] = in.v_i[k] - in.v_j[k];
    spin[k] = in.radi * in.omega_i[k] + in.radj * in.omega_j[k];
  }
  const double meff = lammps_meff(in, frozen);
  const double deltan = radsum - std::sqrt(rsq);
  const double poly = p.hertz() ? std::sqrt(deltan * in.radi * in.radj / radsum) : 1.0;
  static const double kNoHistory[3] = {0.0, 0.0, 0.0};
  return classic_kernel(d, rsq, deltan, poly, meff, vr, spin, p.history() ? in.shear : kNoHistory, p, sliding_eps);
}

ContactForcePass lammps_wall_force_pass(const WallContactInput& in, const LammpsGranParams& p, double rwall,
                                        double sliding_eps) {
  const double* d = in.delta;
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  if (rsq > in.radi * in.radi) return ContactForcePass();
  double vr[3], spin[3];
  for (int k = 0; k < 3; ++k) {
    vr[k] = in.v_i[k] - in.v_wall[k];
    spin[k] = in.radi * in.omega_i[k];
  }
  const double deltan = in.radi - std::sqrt(rsq);
  double poly = 1.0;
  if (p.hertz())
    poly = rwall == 0.0 ? std::sqrt(deltan * in.radi) : std::sqrt(deltan * in.radi * rwall / (rwall + in.radi));
  static const double kNoHistory[3] = {0.0, 0.0, 0.0};
  return classic_kernel(d, rsq, deltan, poly, in.mi, vr, spin, p.history() ? in.shear : kNoHistory, p, sliding_eps);
}

ContactForces lammps_contact_forces(const ContactInput& in, const ContactForcePass& c) {
  ContactForces f = contact_forces(in, c);
  f.cri = in.radi;
  f.crj = in.radj;
  return f;
}

ContactForces lammps_wall_contact_forces(const WallContactInput& in, const ContactForcePass& c) {
  ContactForces f = wall_contact_forces(in, c);
  f.cri = in.radi;
  f.crj = 0.0;
  return f;
}

ContactRates lammps_rates_at_force_pass(const ContactInput& in, const ContactForcePass& c) {
  if (!c.in_contact) return ContactRates();
  return contact_rates(lammps_contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
}

}  // namespace friction
