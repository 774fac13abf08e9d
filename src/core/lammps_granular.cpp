#include "lammps_granular.h"

#include <cmath>

namespace friction {

const char* granular_normal_name(GranularNormal m) {
  switch (m) {
    case GranularNormal::kHooke: return "hooke";
    case GranularNormal::kHertz: return "hertz";
    case GranularNormal::kHertzMaterial: return "hertz/material";
    case GranularNormal::kDmt: return "dmt";
    case GranularNormal::kJkr: return "jkr";
  }
  return "?";
}

const char* granular_tangential_name(GranularTangential m) {
  switch (m) {
    case GranularTangential::kLinearNoHistory: return "linear_nohistory";
    case GranularTangential::kLinearHistory: return "linear_history";
    case GranularTangential::kMindlin: return "mindlin";
    case GranularTangential::kMindlinRescale: return "mindlin_rescale";
    case GranularTangential::kMindlinForce: return "mindlin/force";
    case GranularTangential::kMindlinRescaleForce: return "mindlin_rescale/force";
  }
  return "?";
}

namespace {
constexpr double kPi = 3.14159265358979323846;

// JKR's stored energy along its loading curve as a function of the contact
// radius a, from delta(a) = a^2/R - C a^1/2 and F(a) = A a^3 - B a^3/2
// (A = 4 E*/(3 R), B = 4 sqrt(pi coh E*), C = 2 sqrt(pi coh / E*)):
// U(a) = int F d(delta) = 2A/(5R) a^5 - (2/7)(A C/2 + 2B/R) a^7/2 + (B C/4) a^2,
// up to a constant (jkr_energy subtracts U at the contact's formation).
double jkr_u(double a, double estar, double coh, double reff) {
  const double A = 4.0 * estar / (3.0 * reff), B = 4.0 * std::sqrt(kPi * coh * estar);
  const double C = 2.0 * std::sqrt(kPi * coh / estar);
  return 2.0 * A / (5.0 * reff) * std::pow(a, 5) - (2.0 / 7.0) * (A * C / 2.0 + 2.0 * B / reff) * std::pow(a, 3.5) +
         B * C / 4.0 * a * a;
}
}  // namespace

double jkr_formation_radius(double estar, double coh, double reff) {
  return std::cbrt(std::pow(2.0 * std::sqrt(kPi * coh / estar) * reff, 2));  // a0^(3/2) = C R
}
double jkr_pulloff_radius(double estar, double coh, double reff) {
  return std::cbrt(9.0 * kPi * coh * reff * reff / (4.0 * estar));
}
double jkr_energy(double a, double estar, double coh, double reff) {
  return jkr_u(a, estar, coh, reff) - jkr_u(jkr_formation_radius(estar, coh, reff), estar, coh, reff);
}
double jkr_contact_radius(double dR, double estar, double coh, double reff) {
  // LAMMPS' closed form, in its order
  const double R2 = reff * reff, dR2 = dR * dR;
  const double t0 = coh * coh * R2 * R2 * estar;
  const double t1 = 27.0 * kPi * kPi * t0;
  const double t2 = 8.0 * dR * dR2 * estar * estar * estar;
  const double t3 = 4.0 * dR2 * estar;
  const double sqrt1 = std::fmax(0.0, t0 * (t1 + 2.0 * t2));
  const double t4 = std::cbrt(t1 + t2 + 3.0 * std::sqrt(3.0) * kPi * std::sqrt(sqrt1));
  const double t5 = t3 / t4 + t4 / estar;
  const double sqrt2 = std::fmax(0.0, 2.0 * dR + t5);
  const double t6 = std::sqrt(sqrt2);
  const double sqrt3 = std::fmax(0.0, 4.0 * dR - t5 + 6.0 * std::sqrt(6.0) * coh * kPi * R2 / (estar * t6));
  return (t6 + std::sqrt(sqrt3)) / std::sqrt(6.0);
}
double lammps_wall_jkr_pulloff_distance(const GranularParams& p, double radius) {
  const double coh = p.normal_coeffs[3], estar = 0.75 * p.normal_coeffs[0];
  const double a = std::cbrt(9.0 * kPi * coh * radius / (4.0 * estar));  // FixWallGran::pulloff_distance's
  return a * a / radius - 2.0 * std::sqrt(kPi * coh * a / estar);
}
double lammps_wall_jkr_overlap_energy(const GranularParams& p, double radius, double rwall, double overlap) {
  const double estar = 0.75 * p.normal_coeffs[0], coh = p.normal_coeffs[3];
  const double reff = rwall == 0.0 ? radius : radius * rwall / (radius + rwall);
  return jkr_energy(jkr_contact_radius(overlap * reff, estar, coh, reff), estar, coh, reff);
}
double lammps_wall_jkr_formation_energy(const GranularParams& p, double radius, double rwall) {
  const double d = lammps_wall_jkr_pulloff_distance(p, radius);
  return d < 0.0 ? lammps_wall_jkr_overlap_energy(p, radius, rwall, -d) : 0.0;
}
double lammps_wall_jkr_break_energy(const GranularParams& p, double radius, double rwall) {
  const double d = lammps_wall_jkr_pulloff_distance(p, radius);
  return d > 0.0 ? lammps_wall_jkr_overlap_energy(p, radius, rwall, -d) : 0.0;
}
double jkr_pulloff_energy(const GranularParams& p, double reff) {
  const double estar = 0.75 * p.normal_coeffs[0], coh = p.normal_coeffs[3];
  return jkr_energy(jkr_pulloff_radius(estar, coh, reff), estar, coh, reff);
}

namespace {

// The law on one contact, pair or wall, in PairGranular::compute's order: n
// the unit normal, delta the overlap, reff, meff, vr the relative velocity,
// wr the spins' sum rad_i w_i + rad_j w_j (a wall: rad_i w_i), relrot w_i -
// w_j (a wall: w_i); the histories of `in`.
ContactForcePass granular_kernel(const double n[3], double delta, double reff, double meff, const double vr[3],
                                 const double wr[3], const double relrot[3], const double shear[3],
                                 const double roll_history[3], double twist_history, const GranularParams& p,
                                 double sliding_eps) {
  ContactForcePass out;
  out.in_contact = true;
  const double vnnr = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double dR = delta * reff;

  // normal force: the elastic law, then the damping
  const double E = p.normal_coeffs[0];
  const double coh = p.normal_coeffs[3];
  double knfac = E;
  double fne = knfac * delta;
  double a;
  double stored;  // the contact's stored elastic energy
  if (p.normal == GranularNormal::kJkr) {
    const double estar = 0.75 * E;
    a = jkr_contact_radius(dR, estar, coh, reff);
    const double a2 = a * a;
    knfac = E * a;
    fne = knfac * a2 / reff - 2.0 * kPi * a2 * std::sqrt(4.0 * coh * estar / (kPi * a));
    stored = jkr_energy(a, estar, coh, reff);
  } else {
    a = std::sqrt(dR);
    if (p.normal != GranularNormal::kHooke) {
      fne *= a;
      knfac *= a;
    }
    stored = (p.normal == GranularNormal::kHooke ? 0.5 : 0.4) * fne * delta;
  }
  const double fn_elastic = fne;  // the Hooke, Hertz or JKR law's (JKR: with its adhesion)
  double fn_cohesion = 0.0;
  if (p.normal == GranularNormal::kDmt) {
    fn_cohesion = -4.0 * kPi * coh * reff;
    fne += fn_cohesion;
  }
  double damp_normal = 0.0;
  switch (p.damping) {
    case GranularDamping::kVelocity: damp_normal = 1.0; break;
    case GranularDamping::kMassVelocity: damp_normal = meff; break;
    case GranularDamping::kViscoelastic: damp_normal = a * meff; break;
    case GranularDamping::kTsuji: damp_normal = std::sqrt(meff * knfac); break;
    case GranularDamping::kNone: damp_normal = 0.0; break;
  }
  const double damp_normal_prefactor = p.normal_coeffs[1] * damp_normal;
  const double fdamp = -damp_normal_prefactor * vnnr;
  double fntot = fne + fdamp;
  out.force_limited = p.limit_damping && fntot < 0.0;
  if (out.force_limited) fntot = 0.0;

  // the contact-point tangential velocity, from the full radii (as there)
  const double vt[3] = {vr[0] - n[0] * vnnr, vr[1] - n[1] * vnnr, vr[2] - n[2] * vnnr};
  const double vtr[3] = {vt[0] - (n[2] * wr[1] - n[1] * wr[2]), vt[1] - (n[0] * wr[2] - n[2] * wr[0]),
                         vt[2] - (n[1] * wr[0] - n[0] * wr[1])};
  const double vrel = std::sqrt(vtr[0] * vtr[0] + vtr[1] * vtr[1] + vtr[2] * vtr[2]);

  const double fncrit = p.normal == GranularNormal::kDmt   ? std::fabs(fne + 2.0 * 4.0 * kPi * coh * reff)
                        : p.normal == GranularNormal::kJkr ? std::fabs(fne + 2.0 * 3.0 * kPi * coh * reff)
                                                           : std::fabs(fntot);
  const double fscrit = p.tangential_coeffs[2] * fncrit;
  double k_tangential = p.tangential_coeffs[0];
  const double damp_tangential = p.tangential_coeffs[1] * damp_normal_prefactor;
  double fs[3];
  if (p.tangential_history) {
    if (p.mindlin()) k_tangential *= a;
    const double* h = shear;
    for (int k = 0; k < 3; ++k)
      fs[k] = p.force_history() ? h[k] - damp_tangential * vtr[k] : -k_tangential * h[k] - damp_tangential * vtr[k];
    const double mag = std::sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
    out.sliding = mag >= fscrit * (1.0 - sliding_eps);
    if (out.sliding && mag > fscrit) {  // LAMMPS' own rescale; ratio ~ 1 after one
      const bool history = h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0;
      const double ratio = history ? fscrit / mag : 0.0;
      for (double& f : fs) f *= ratio;
    }
  } else {  // linear_nohistory: the damping alone, its magnitude capped
    const double f = damp_tangential * vrel;
    out.sliding = f > fscrit;
    const double ft = vrel != 0.0 ? std::fmin(fscrit, f) / vrel : 0.0;
    for (int k = 0; k < 3; ++k) fs[k] = -ft * vtr[k];
  }

  if (p.roll) {
    const double vrl[3] = {reff * (relrot[1] * n[2] - relrot[2] * n[1]), reff * (relrot[2] * n[0] - relrot[0] * n[2]),
                           reff * (relrot[0] * n[1] - relrot[1] * n[0])};
    const double k_roll = p.roll_coeffs[0], damp_roll = p.roll_coeffs[1];
    const double frcrit = p.roll_coeffs[2] * fncrit;
    const double* h = roll_history;
    double fr[3];
    for (int k = 0; k < 3; ++k) fr[k] = -k_roll * h[k] - damp_roll * vrl[k];
    const double mag = std::sqrt(fr[0] * fr[0] + fr[1] * fr[1] + fr[2] * fr[2]);
    out.roll.at_limit = mag >= frcrit * (1.0 - sliding_eps);
    if (out.roll.at_limit && mag > frcrit) {
      const bool history = h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0;
      const double ratio = history ? frcrit / mag : 0.0;
      for (double& f : fr) f *= ratio;
    }
    // torque Reff n x fr on i: RollingTorque's t is minus that (-t on i)
    const double tor[3] = {reff * (n[1] * fr[2] - n[2] * fr[1]), reff * (n[2] * fr[0] - n[0] * fr[2]),
                           reff * (n[0] * fr[1] - n[1] * fr[0])};
    for (int k = 0; k < 3; ++k) out.roll.t[k] = -tor[k];
    if (!out.roll.at_limit) {  // the dashpot's part, -damp_roll vrl, of fr
      const double fd[3] = {-damp_roll * vrl[0], -damp_roll * vrl[1], -damp_roll * vrl[2]};
      out.roll.t_damp[0] = -reff * (n[1] * fd[2] - n[2] * fd[1]);
      out.roll.t_damp[1] = -reff * (n[2] * fd[0] - n[0] * fd[2]);
      out.roll.t_damp[2] = -reff * (n[0] * fd[1] - n[1] * fd[0]);
    }
    out.roll.kr = k_roll;
    out.has_roll = true;
  }
  if (p.twist != GranularTwist::kNone) {
    const double magtwist = relrot[0] * n[0] + relrot[1] * n[1] + relrot[2] * n[2];
    double k_twist, damp_twist, mu_twist;
    if (p.twist == GranularTwist::kMarshall) {
      k_twist = 0.5 * k_tangential * a * a;
      damp_twist = 0.5 * damp_tangential * a * a;
      mu_twist = 2.0 / 3.0 * a * p.tangential_coeffs[2];
    } else {
      k_twist = p.twist_coeffs[0];
      damp_twist = p.twist_coeffs[1];
      mu_twist = p.twist_coeffs[2];
    }
    double m = -k_twist * twist_history - damp_twist * magtwist;
    const double mtcrit = mu_twist * fncrit;
    out.twist_at_limit = std::fabs(m) >= mtcrit * (1.0 - sliding_eps);
    const double sign = (magtwist > 0.0) - (magtwist < 0.0);
    if (std::fabs(m) > mtcrit) m = -mtcrit * sign;
    out.t_twist = m;
    out.t_twist_damp = out.twist_at_limit ? 0.0 : -damp_twist * magtwist;
    out.has_twist = true;
  }

  for (int k = 0; k < 3; ++k) {
    out.en[k] = n[k];
    out.vtr[k] = vtr[k];
    out.f_t[k] = fs[k];
  }
  out.deltan = delta;
  out.vn = vnnr;
  out.kn = knfac;
  out.kt = k_tangential;
  out.gamman = damp_normal_prefactor;
  out.gammat = damp_tangential;  // a sticking contact's damping part is -gammat vtr (lammps_granular_forces)
  out.fn_cohesion = fn_cohesion;
  out.cohesion_energy = fn_cohesion * delta;
  out.fn_elastic = fn_elastic;
  out.hysteresis_energy = stored;
  // the normal force along en without the adhesion: elastic + the non-elastic rest
  out.fn = fntot - fn_cohesion;
  out.fn_viscous = out.force_limited ? -(fn_elastic + fn_cohesion) : fdamp;
  return out;
}

}  // namespace

ContactForcePass lammps_granular_force_pass(const ContactInput& in, const GranularParams& p, LammpsFrozen frozen,
                                            double sliding_eps) {
  const double* d = in.delta;
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double radsum = in.radi + in.radj;
  // jkr: the pair's touch flag after the force pass (it holds beyond contact, to pull-off)
  if (p.normal == GranularNormal::kJkr ? !in.touch : rsq >= radsum * radsum) return ContactForcePass();
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};
  const double vr[3] = {in.v_i[0] - in.v_j[0], in.v_i[1] - in.v_j[1], in.v_i[2] - in.v_j[2]};
  const double meff = lammps_meff(in, frozen);
  const double reff = in.radi * in.radj / radsum;
  const double wr[3] = {in.radi * in.omega_i[0] + in.radj * in.omega_j[0],
                        in.radi * in.omega_i[1] + in.radj * in.omega_j[1],
                        in.radi * in.omega_i[2] + in.radj * in.omega_j[2]};
  const double relrot[3] = {in.omega_i[0] - in.omega_j[0], in.omega_i[1] - in.omega_j[1],
                            in.omega_i[2] - in.omega_j[2]};
  return granular_kernel(n, radsum - r, reff, meff, vr, wr, relrot, in.shear, in.roll_history, in.twist_history, p,
                         sliding_eps);
}

ContactForcePass lammps_granular_wall_force_pass(const WallContactInput& in, const GranularParams& p, double rwall,
                                                 double sliding_eps) {
  const double* d = in.delta;
  const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  // jkr: the wall's touch flag (its history slot 0) after the force pass
  if (p.normal == GranularNormal::kJkr ? !in.touch : rsq > in.radi * in.radi) return ContactForcePass();
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};
  const double vr[3] = {in.v_i[0] - in.v_wall[0], in.v_i[1] - in.v_wall[1], in.v_i[2] - in.v_wall[2]};
  const double reff = rwall == 0.0 ? in.radi : in.radi * rwall / (in.radi + rwall);
  const double wr[3] = {in.radi * in.omega_i[0], in.radi * in.omega_i[1], in.radi * in.omega_i[2]};
  ContactForcePass c = granular_kernel(n, in.radi - r, reff, in.mi, vr, wr, in.omega_i, in.shear, in.roll_history,
                                       in.twist_history, p, sliding_eps);
  // jkr: the stored energy from where the wall's contact formed
  if (p.normal == GranularNormal::kJkr) c.hysteresis_energy -= lammps_wall_jkr_formation_energy(p, in.radi, rwall);
  return c;
}

ContactForces lammps_granular_forces(const ContactInput& in, const ContactForcePass& c) {
  ContactForces f = contact_forces(in, c);
  for (int k = 0; k < 3; ++k) f.f_t_damp[k] = c.sliding ? 0.0 : -c.gammat * c.vtr[k];
  return f;
}

ContactForces lammps_granular_wall_forces(const WallContactInput& in, const ContactForcePass& c) {
  ContactForces f = wall_contact_forces(in, c);
  for (int k = 0; k < 3; ++k) f.f_t_damp[k] = c.sliding ? 0.0 : -c.gammat * c.vtr[k];
  f.cri = in.radi;  // FixWallGran::granular's lever arm: the full radius
  f.crj = 0.0;
  return f;
}

}  // namespace friction
