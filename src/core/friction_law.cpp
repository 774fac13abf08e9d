#include "friction_law.h"

#include <cmath>

#include "layer_geometry.h"

namespace friction {

namespace {
bool sample_finite(const FrictionSample& s) {
  const double scalars[] = {s.n_grains, s.n_contacts, s.n_sliding, s.sum_gamma_n,
                            s.sum_gamma_s_paper, s.sum_gamma_s_actual, s.sum_gamma_t_damp,
                            s.solid_volume, s.volume, s.shear_rate, s.density, s.sum_stick_power};
  for (double x : scalars)
    if (!std::isfinite(x)) return false;
  for (const auto& row : s.branch_force)
    for (double x : row)
      if (!std::isfinite(x)) return false;
  for (const auto& row : s.kinetic_stress)
    for (double x : row)
      if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

double shear_in_flow_sense(const double sigma[3][3], double shear_rate) {
  return -sigma[1][0] * (shear_rate < 0.0 ? -1.0 : 1.0);
}

FrictionQuantities friction_quantities(const FrictionSample& s) {
  FrictionQuantities q;
  unsigned st = kFrictionOk;
  if (!sample_finite(s)) st |= kNonFiniteInput;
  if (!(s.n_grains > 0.0)) st |= kNoGrains;
  if (!(s.n_contacts > 0.0)) st |= kNoContacts;
  if (!(s.volume > 0.0) || !(s.solid_volume > 0.0)) st |= kNonPositiveVolume;
  if (s.shear_rate == 0.0) st |= kZeroShearRate;
  if (!(s.density > 0.0)) st |= kNonPositiveDensity;

  if (s.n_grains > 0.0) {
    q.z = 2.0 * s.n_contacts / s.n_grains;
    q.d = mean_diameter(s.solid_volume, s.n_grains);
  }
  if (s.volume > 0.0) {
    q.phi = s.solid_volume > 0.0 ? s.solid_volume / s.volume : 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) q.sigma[a][b] = s.branch_force[a][b] / s.volume;
  }
  q.pressure = q.sigma[1][1];
  if (!(q.pressure > 0.0)) st |= kNonPositivePressure;

  if (s.n_contacts > 0.0) {
    q.mean_gamma_n = s.sum_gamma_n / s.n_contacts;
    q.mean_gamma_s_paper = s.sum_gamma_s_paper / s.n_contacts;
    q.mean_gamma_s_actual = s.sum_gamma_s_actual / s.n_contacts;
    q.mean_gamma_t_damp = s.sum_gamma_t_damp / s.n_contacts;
    q.sliding_fraction = s.n_sliding / s.n_contacts;
  }
  if (s.n_sliding > 0.0) q.mean_gamma_s_paper_sliding = s.sum_gamma_s_paper / s.n_sliding;
  q.total_dissipation = s.sum_gamma_n + s.sum_gamma_s_actual + s.sum_gamma_t_damp + s.sum_gamma_r + s.sum_gamma_p +
                        s.sum_gamma_r_visc + s.sum_gamma_tw + s.sum_gamma_tw_visc + s.sum_gamma_jkr;
  // the incremental springs'
  const double spring_work = s.sum_stick_power + s.sum_roll_spring_power + s.sum_twist_spring_power;
  q.total_dissipation_paper = s.sum_gamma_n + s.sum_gamma_s_paper;

  const double p = q.pressure;
  const double abs_rate = std::fabs(s.shear_rate);
  if (p > 0.0 && s.density > 0.0) {
    q.inertial_number = abs_rate * q.d / std::sqrt(p / s.density);
    q.gamma_tilde = kPi * q.d * q.d * std::pow(p, 1.5) / (3.0 * std::sqrt(s.density));
  }
  if (p > 0.0) {
    const double sgn = s.shear_rate < 0.0 ? -1.0 : 1.0;
    q.mu_stress = -q.sigma[1][0] * sgn / p;
    q.shear_stress = q.mu_stress * p;
    if (abs_rate > 0.0) {
      q.mu_eq4 = q.total_dissipation / (p * abs_rate * s.volume);
      q.mu_eq4_work = (q.total_dissipation + spring_work) / (p * (abs_rate * s.volume));
    }
  }
  q.pressure_kinetic = s.kinetic_stress[1][1];
  q.shear_kinetic = shear_in_flow_sense(s.kinetic_stress, s.shear_rate);
  q.pressure_total = p + q.pressure_kinetic;
  q.shear_total = q.shear_stress + q.shear_kinetic;
  if (q.pressure_total > 0.0) {
    q.mu_total = q.shear_total / q.pressure_total;
    if (abs_rate > 0.0 && s.volume > 0.0)
      q.mu_eq4_total = (q.total_dissipation + spring_work) / (q.pressure_total * (abs_rate * s.volume));
  }
  if (q.inertial_number > 0.0 && q.gamma_tilde > 0.0) {
    q.zphi_over_i = q.z * q.phi / q.inertial_number;
    const double f = q.zphi_over_i / q.gamma_tilde;  // Eq. 6 prefactor [time/energy]
    q.mu_n = f * q.mean_gamma_n;
    q.mu_s_paper = f * q.mean_gamma_s_paper;
    q.mu_s_actual = f * q.mean_gamma_s_actual;
    q.mu_t_damp = f * q.mean_gamma_t_damp;
    q.mu_eq6_paper = q.mu_n + q.mu_s_paper;
    q.mu_eq6_actual = q.mu_n + q.mu_s_actual;
    q.mu_eq6_all = q.mu_n + q.mu_s_actual + q.mu_t_damp;
    if (s.n_contacts > 0.0)
      q.mu_r = f * ((s.sum_gamma_r + s.sum_roll_spring_power + s.sum_gamma_r_visc) / s.n_contacts);
    if (s.n_contacts > 0.0) q.mu_plastic = f * (s.sum_gamma_p / s.n_contacts);
    if (s.n_contacts > 0.0)
      q.mu_twist = f * ((s.sum_gamma_tw + s.sum_gamma_tw_visc + s.sum_twist_spring_power) / s.n_contacts);
  }
  q.status = st;
  return q;
}

}  // namespace friction
