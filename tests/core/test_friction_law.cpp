// The friction relation (Eqs. 4-9) on synthetic sums with hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/friction_law.h"
#include "core/contact_law.h"

using friction::friction_quantities;
using friction::FrictionQuantities;
using friction::FrictionSample;

namespace {
// d = 1e-3, N_p = 1000 so V_s = N_p pi d^3 / 6; phi = 0.6; Z = 4; P = 1000,
// sigma_yx = -400 (top moving +x), gammadot = 10, rho = 2500.
FrictionSample sample() {
  FrictionSample s;
  s.n_grains = 1000.0;
  s.n_contacts = 2000.0;
  s.n_sliding = 500.0;
  s.solid_volume = 1000.0 * M_PI * 1e-9 / 6.0;
  s.volume = s.solid_volume / 0.6;
  s.branch_force[1][1] = 1000.0 * s.volume;
  s.branch_force[1][0] = -400.0 * s.volume;
  s.branch_force[0][0] = 900.0 * s.volume;
  s.shear_rate = 10.0;
  s.density = 2500.0;
  s.sum_gamma_n = 2e-3;
  s.sum_gamma_s_paper = 1e-3;
  s.sum_gamma_s_actual = 0.8e-3;
  s.sum_gamma_t_damp = 0.1e-3;
  return s;
}
}  // namespace

TEST(FrictionLaw, HandComputedSample) {
  const FrictionSample s = sample();
  const FrictionQuantities q = friction_quantities(s);
  EXPECT_EQ(q.status, friction::kFrictionOk);
  EXPECT_NEAR(q.d, 1e-3, 1e-15);
  EXPECT_NEAR(q.phi, 0.6, 1e-14);
  EXPECT_DOUBLE_EQ(q.z, 4.0);
  EXPECT_NEAR(q.pressure, 1000.0, 1e-10);
  EXPECT_NEAR(q.sigma[0][0], 900.0, 1e-10);
  EXPECT_NEAR(q.mu_stress, 0.4, 1e-13);
  // I = 10 * 1e-3 / sqrt(1000 / 2500) = 0.01 / sqrt(0.4)
  const double I = 0.01 / std::sqrt(0.4);
  EXPECT_NEAR(q.inertial_number, I, 1e-14);
  // Gamma~ = pi 1e-6 1000^1.5 / (3 * 50)
  const double gt = M_PI * 1e-6 * std::pow(1000.0, 1.5) / 150.0;
  EXPECT_NEAR(q.gamma_tilde, gt, 1e-15);
  EXPECT_NEAR(q.zphi_over_i, 2.4 / I, 1e-10);
  EXPECT_DOUBLE_EQ(q.mean_gamma_n, 1e-6);
  EXPECT_DOUBLE_EQ(q.mean_gamma_s_paper, 0.5e-6);
  EXPECT_DOUBLE_EQ(q.mean_gamma_s_paper_sliding, 2e-6);
  EXPECT_DOUBLE_EQ(q.sliding_fraction, 0.25);
  EXPECT_DOUBLE_EQ(q.total_dissipation, 2.9e-3);
  EXPECT_DOUBLE_EQ(q.total_dissipation_paper, 3e-3);
  // Eq. 9 by hand: (2.4 / I) * <Gamma> / Gamma~.
  EXPECT_NEAR(q.mu_n, 2.4 / I * 1e-6 / gt, 1e-12);
  EXPECT_NEAR(q.mu_s_paper, 2.4 / I * 0.5e-6 / gt, 1e-12);
  EXPECT_NEAR(q.mu_s_actual, 2.4 / I * 0.4e-6 / gt, 1e-12);
  EXPECT_NEAR(q.mu_t_damp, 2.4 / I * 0.05e-6 / gt, 1e-12);
  // Eq. 4 by hand: sum / (P gammadot V).
  EXPECT_NEAR(q.mu_eq4, 2.9e-3 / (1000.0 * 10.0 * s.volume), 1e-10);
}

TEST(FrictionLaw, Eq6EqualsEq4OnRandomSamples) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  for (int k = 0; k < 200; ++k) {
    FrictionSample s;
    s.n_grains = std::floor(100.0 * u(gen));
    s.n_contacts = std::floor(200.0 * u(gen));
    s.n_sliding = 0.1 * s.n_contacts;
    s.solid_volume = 1e-6 * u(gen);
    s.volume = s.solid_volume * (1.0 + u(gen));
    s.branch_force[1][1] = 1e3 * u(gen) * s.volume;
    s.branch_force[1][0] = -0.3 * s.branch_force[1][1];
    s.shear_rate = (k % 2 ? 1.0 : -1.0) * u(gen);
    s.density = 1e3 * u(gen);
    s.sum_gamma_n = u(gen);
    s.sum_gamma_s_paper = u(gen);
    s.sum_gamma_s_actual = u(gen);
    s.sum_gamma_t_damp = u(gen);
    const FrictionQuantities q = friction_quantities(s);
    ASSERT_EQ(q.status, friction::kFrictionOk);
    const double pgv = s.branch_force[1][1] / s.volume * std::fabs(s.shear_rate) * s.volume;
    const double tol = 1e-12;
    EXPECT_NEAR(q.mu_eq6_all / q.mu_eq4, 1.0, tol);
    EXPECT_NEAR(q.mu_eq6_all * pgv / q.total_dissipation, 1.0, tol);
    EXPECT_NEAR(q.mu_eq6_paper * pgv / (s.sum_gamma_n + s.sum_gamma_s_paper), 1.0, tol);
    EXPECT_NEAR(q.mu_eq6_actual * pgv / (s.sum_gamma_n + s.sum_gamma_s_actual), 1.0, tol);
    EXPECT_NEAR(q.mu_n * pgv / s.sum_gamma_n, 1.0, tol);
    // Eq. 5 form: (Z phi / I) 3 sqrt(rho) / (pi d^2 P^1.5) <Gamma>.
    const double p = q.pressure;
    const double eq5 = q.z * q.phi / q.inertial_number * 3.0 * std::sqrt(s.density) /
                       (M_PI * q.d * q.d * std::pow(p, 1.5)) * (q.total_dissipation / s.n_contacts);
    EXPECT_NEAR(eq5 / q.mu_eq4, 1.0, tol);
    EXPECT_NEAR(q.mu_stress, 0.3 * (s.shear_rate < 0 ? -1.0 : 1.0), 1e-14);
  }
}

TEST(FrictionLaw, StressSignFromAContactOfTheKernel) {
  // Grain i above j (l = +y), i sliding in +x over j: friction drags i back.
  friction::ContactInput in;
  in.delta[1] = 1.99;
  in.radi = in.radj = 1.0;
  in.mi = in.mj = 1.0;
  in.v_i[0] = 1.0;
  in.shear[0] = 1.0;  // far over the cap
  friction::ContactLaw p;
  p.k_n = 1e5;
  p.k_t = 5e4;
  p.mu = 0.3;
  const friction::ContactForcePass c = friction::hertz_history_force_pass(in, p);
  ASSERT_TRUE(c.sliding);
  double f[3];
  friction::total_force(c, f);
  FrictionSample s = sample();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s.branch_force[a][b] = in.delta[a] * f[b];
  const FrictionQuantities q = friction_quantities(s);
  EXPECT_GT(q.sigma[1][1], 0.0);  // compression positive
  EXPECT_LT(q.sigma[1][0], 0.0);  // l_y f_x < 0 for gammadot = du_x/dy > 0
  EXPECT_NEAR(q.mu_stress, 0.3, 1e-12);  // the contact's own friction coefficient
}

TEST(FrictionLaw, GuardsNeverProduceNaN) {
  auto finite = [](const FrictionQuantities& q) {
    const double v[] = {q.d, q.phi, q.pressure, q.z, q.inertial_number, q.gamma_tilde,
                        q.zphi_over_i, q.mean_gamma_n, q.mean_gamma_s_paper_sliding,
                        q.sliding_fraction, q.mu_n, q.mu_s_paper, q.mu_eq6_all, q.mu_eq4,
                        q.mu_stress};
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  FrictionSample s = sample();
  s.n_contacts = 0.0;
  s.n_sliding = 0.0;
  FrictionQuantities q = friction_quantities(s);
  EXPECT_TRUE(q.status & friction::kNoContacts);
  EXPECT_TRUE(finite(q));
  EXPECT_EQ(q.mean_gamma_n, 0.0);
  EXPECT_EQ(q.sliding_fraction, 0.0);
  EXPECT_EQ(q.mean_gamma_s_paper_sliding, 0.0);

  s = sample();
  s.shear_rate = 0.0;
  q = friction_quantities(s);
  EXPECT_EQ(q.status, unsigned(friction::kZeroShearRate));
  EXPECT_TRUE(finite(q));
  EXPECT_EQ(q.inertial_number, 0.0);
  EXPECT_EQ(q.mu_eq4, 0.0);
  EXPECT_EQ(q.mu_n, 0.0);
  EXPECT_NEAR(q.mu_stress, 0.4, 1e-13);  // stress ratio still defined

  for (double syy : {0.0, -5.0}) {
    s = sample();
    s.branch_force[1][1] = syy;
    q = friction_quantities(s);
    EXPECT_TRUE(q.status & friction::kNonPositivePressure);
    EXPECT_TRUE(finite(q));
    EXPECT_EQ(q.mu_stress, 0.0);
    EXPECT_EQ(q.gamma_tilde, 0.0);
    EXPECT_EQ(q.mu_eq6_all, 0.0);
  }

  s = sample();
  s.n_grains = 0.0;
  q = friction_quantities(s);
  EXPECT_TRUE(q.status & friction::kNoGrains);
  EXPECT_TRUE(finite(q));
  EXPECT_EQ(q.d, 0.0);

  s = sample();
  s.volume = 0.0;
  q = friction_quantities(s);
  EXPECT_TRUE(q.status & friction::kNonPositiveVolume);
  EXPECT_TRUE(q.status & friction::kNonPositivePressure);
  EXPECT_TRUE(finite(q));

  s = sample();
  s.density = 0.0;
  q = friction_quantities(s);
  EXPECT_EQ(q.status, unsigned(friction::kNonPositiveDensity));
  EXPECT_TRUE(finite(q));

  s = sample();
  s.sum_gamma_n = NAN;
  EXPECT_TRUE(friction_quantities(s).status & friction::kNonFiniteInput);
}
