#include "contact_power.h"

#include <cmath>

#include "vec3.h"

namespace friction {

ContactForces contact_forces(const HertzContactInput& in, const HertzForcePass& c) {
  ContactForces f;
  for (int k = 0; k < 3; ++k) {
    f.en[k] = c.en[k];
    f.f_t[k] = c.f_t[k];
    // sticking branch: f_t = -kt shear - gammat vtr; the damping part is f_t + kt shear
    f.f_t_damp[k] = c.sliding ? 0.0 : c.f_t[k] + c.kt * in.shear[k];
  }
  f.fn_viscous = c.fn_viscous;
  f.cri = in.radi - 0.5 * c.deltan;
  f.crj = in.radj - 0.5 * c.deltan;
  f.sliding = c.sliding;
  return f;
}

ContactRates contact_rates(const ContactForces& f, const double v_i[3], const double v_j[3],
                           const double omega_i[3], const double omega_j[3]) {
  const double* en = f.en;
  double vr[3], w[3], w_x_en[3];
  for (int k = 0; k < 3; ++k) {
    vr[k] = v_i[k] - v_j[k];
    w[k] = f.cri * omega_i[k] + f.crj * omega_j[k];
  }
  const double vn = dot3(vr, en);
  // contact-point tangential velocity: vt - (cri w_i + crj w_j) x en
  cross3(w, en, w_x_en);
  double vt[3];
  for (int k = 0; k < 3; ++k) vt[k] = vr[k] - vn * en[k] - w_x_en[k];
  ContactRates r;
  r.gamma_n = -f.fn_viscous * vn;
  const double ft_vt = dot3(f.f_t, vt);
  if (f.sliding) {
    r.gamma_s_actual = -ft_vt;
    r.gamma_s_paper = std::sqrt(dot3(f.f_t, f.f_t)) * std::sqrt(dot3(vt, vt));
  } else {
    r.gamma_t_damp = -dot3(f.f_t_damp, vt);
    r.sticking_spring_power = -ft_vt - r.gamma_t_damp;
  }
  return r;
}

ContactRates rates_at_force_pass(const HertzContactInput& in, const HertzForcePass& c) {
  if (!c.in_contact) return ContactRates();
  return contact_rates(contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
}

}  // namespace friction
