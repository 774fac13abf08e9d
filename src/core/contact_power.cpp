#include "contact_power.h"

#include <cmath>

namespace friction {

namespace {
// What the rates need, with the contact's spin levers cri, crj.
ContactForces forces_of(const double shear[3], const ContactForcePass& c, double cri, double crj) {
  ContactForces f;
  for (int k = 0; k < 3; ++k) {
    f.en[k] = c.en[k];
    f.f_t[k] = c.f_t[k];
    // sticking branch: f_t = -kt shear - gammat vtr; the damping part is f_t + kt shear
    f.f_t_damp[k] = c.sliding ? 0.0 : c.f_t[k] + c.kt * shear[k];
  }
  f.fn_viscous = c.fn_viscous;
  f.cri = cri;
  f.crj = crj;
  f.sliding = c.sliding;
  f.has_roll = c.has_roll;
  if (c.has_roll) {
    for (int k = 0; k < 3; ++k) f.t_roll[k] = c.roll.t[k];
    for (int k = 0; k < 3; ++k) f.t_roll_damp[k] = c.roll.t_damp[k];
    f.roll_at_limit = c.roll.at_limit;
  }
  f.plastic_slope = c.plastic_slope;
  f.has_twist = c.has_twist;
  f.t_twist = c.t_twist;
  f.t_twist_damp = c.t_twist_damp;
  f.twist_at_limit = c.twist_at_limit;
  return f;
}
}  // namespace

ContactForces contact_forces(const ContactInput& in, const ContactForcePass& c) {
  return forces_of(in.shear, c, in.radi - 0.5 * c.deltan, in.radj - 0.5 * c.deltan);
}

ContactForces wall_contact_forces(const WallContactInput& in, const ContactForcePass& c) {
  return forces_of(in.shear, c, in.radi - 0.5 * in.overlap, 0.0);
}

void contact_torques(const ContactForces& f, double torque_i[3], double torque_j[3]) {
  const double* en = f.en;
  const double* ft = f.f_t;
  const double tor[3] = {en[1] * ft[2] - en[2] * ft[1], en[2] * ft[0] - en[0] * ft[2], en[0] * ft[1] - en[1] * ft[0]};
  for (int k = 0; k < 3; ++k) {
    torque_i[k] = -f.cri * tor[k] - f.t_roll[k] + f.t_twist * en[k];
    torque_j[k] = -f.crj * tor[k] + f.t_roll[k] - f.t_twist * en[k];
  }
}

ContactRates contact_rates(const ContactForces& f, const double v_i[3], const double v_j[3],
                           const double omega_i[3], const double omega_j[3]) {
  const double* en = f.en;
  double vr[3], w[3];
  for (int k = 0; k < 3; ++k) {
    vr[k] = v_i[k] - v_j[k];
    w[k] = f.cri * omega_i[k] + f.crj * omega_j[k];
  }
  const double vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2];
  // contact-point tangential velocity: vt - (cri w_i + crj w_j) x en
  const double vt[3] = {vr[0] - vn * en[0] - (w[1] * en[2] - w[2] * en[1]),
                        vr[1] - vn * en[1] - (w[2] * en[0] - w[0] * en[2]),
                        vr[2] - vn * en[2] - (w[0] * en[1] - w[1] * en[0])};
  ContactRates r;
  r.gamma_n = -f.fn_viscous * vn;
  if (f.plastic_slope != 0.0) r.gamma_p = std::fmax(0.0, -f.plastic_slope * vn);  // d(deltan)/dt = -vn
  const double ft_vt = f.f_t[0] * vt[0] + f.f_t[1] * vt[1] + f.f_t[2] * vt[2];
  if (f.sliding) {
    r.gamma_s_actual = -ft_vt;
    r.gamma_s_paper = std::sqrt(f.f_t[0] * f.f_t[0] + f.f_t[1] * f.f_t[1] + f.f_t[2] * f.f_t[2]) *
                      std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
  } else {
    r.gamma_t_damp = -(f.f_t_damp[0] * vt[0] + f.f_t_damp[1] * vt[1] + f.f_t_damp[2] * vt[2]);
    r.sticking_spring_power = -ft_vt - r.gamma_t_damp;
  }
  if (f.has_twist) {
    // the power of t_twist en on i and -t_twist en on j: t_twist (w_i - w_j) . en
    const double w_n = (omega_i[0] - omega_j[0]) * en[0] + (omega_i[1] - omega_j[1]) * en[1] +
                       (omega_i[2] - omega_j[2]) * en[2];
    if (f.twist_at_limit) {
      r.gamma_tw = -f.t_twist * w_n;
    } else {
      r.gamma_tw_visc = -f.t_twist_damp * w_n;
      r.twist_spring_power = -(f.t_twist - f.t_twist_damp) * w_n;
    }
  }
  if (!f.has_roll) return r;  // no rolling model: no rolling power
  const double* t = f.t_roll;
  const double p_roll = t[0] * (omega_i[0] - omega_j[0]) + t[1] * (omega_i[1] - omega_j[1]) +
                        t[2] * (omega_i[2] - omega_j[2]);
  if (f.roll_at_limit) {
    r.gamma_r = p_roll;
  } else {
    // the spring's and the dashpot's parts (t_damp = 0 but for epsd, epsd3)
    const double* d = f.t_roll_damp;
    const double p_damp = d[0] * (omega_i[0] - omega_j[0]) + d[1] * (omega_i[1] - omega_j[1]) +
                          d[2] * (omega_i[2] - omega_j[2]);
    r.roll_spring_power = p_roll - p_damp;  // (exactly p_roll without a dashpot)
    r.gamma_r_visc = p_damp;
  }
  return r;
}

ContactRates rates_at_force_pass(const ContactInput& in, const ContactForcePass& c) {
  if (!c.in_contact) return ContactRates();
  return contact_rates(contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
}

ContactRates wall_rates_at_force_pass(const WallContactInput& in, const ContactForcePass& c) {
  if (!c.in_contact) return ContactRates();
  const double no_spin[3] = {0.0, 0.0, 0.0};
  return contact_rates(wall_contact_forces(in, c), in.v_i, in.v_wall, in.omega_i, no_spin);
}

double wall_power_input(const ContactForcePass& c, const double v_wall[3]) {
  if (!c.in_contact) return 0.0;
  double f[3];
  total_force(c, f);
  return f[0] * v_wall[0] + f[1] * v_wall[1] + f[2] * v_wall[2];
}

}  // namespace friction
