// The friction relation of Hurley & Andrade (2015) from one sample's sums over
// a flowing layer of volume V, engine-independent.
//
//   Eq. 4  mu = N_c <Gamma_c> / (sigma_yy gammadot V)
//   Eq. 6  mu = (Z phi / I) <Gamma_c> / Gamma~,   Gamma~ = pi d^2 sigma_yy^1.5 / (3 sqrt(rho))
//   Eq. 7  sigma_ij = (1/V) sum_c l_i f_j,  mu = sigma_yx / sigma_yy
//   Eq. 9  mu_n = (Z phi / I) <Gamma_n> / Gamma~,  mu_s likewise
// with Z = 2 N_c / N_p, phi = V_s / V, N_p (4/3) pi d^3 / 8 = V_s (mean_diameter),
// I = gammadot d / sqrt(sigma_yy / rho). Eqs. 4 and 6 are algebraically equal.
//
// Averages <.> are over ALL N_c contacts (the sliding-only Gamma_s average of
// the paper's text would not add up to Eq. 8); the sliding-only one is given too.
//
// Stress sign. l = x_i - x_j and f = force on i from j: a repulsive contact has
// f parallel to l, so l_y f_y > 0 and sigma = sum l f / V is already
// compressive-positive (it is LAMMPS' pair pressure tensor): sigma_yy = P > 0.
// In that convention the shear component is NEGATIVE for gammadot = du_x/dy > 0
// (top moving +x): the grain above is dragged back (l_y > 0, f_x < 0), and
// force chains lie along the compressive axis (1,-1) (l_x l_y < 0). The paper's
// energy balance (Eq. 2, D_xy sigma_yx = power in) uses the tension-positive
// shear stress tau = -sigma_yx. We therefore return sigma as computed
// (compressive-positive, all components) and
//   mu_stress = -sigma_yx sgn(gammadot) / sigma_yy   (sgn(0) := +1),
// positive for a dissipating flow of either orientation; gammadot enters
// I and Eq. 4 as |gammadot| (the paper's |gammadot| in 3D).
//
// Guards: no NaN or inf from a division by zero. Outputs whose inputs are
// out of range are set to 0 and `status` gets the matching bit:
//   kNoGrains (N_p <= 0)             d = Z = 0
//   kNonPositiveVolume (V <= 0 or V_s <= 0)  phi = 0; d = 0 if V_s <= 0; sigma = 0 if V <= 0
//   kNoContacts (N_c <= 0)           all <Gamma>, sliding_fraction = 0
//   kNonPositivePressure (sigma_yy <= 0), kNonPositiveDensity (rho <= 0):
//                                    I = Gamma~ = 0, mu_stress = mu_eq4 = 0
//   kZeroShearRate (gammadot == 0)   I = 0, mu_eq4 = 0
// and zphi_over_i and all Eq. 6/9 mu's are 0 whenever I or Gamma~ is 0.
// kNonFiniteInput flags a NaN/inf input (results then are not guarded).
#pragma once

namespace friction {

enum FrictionStatus : unsigned {
  kFrictionOk = 0,
  kNoGrains = 1u << 0,
  kNoContacts = 1u << 1,
  kNonPositiveVolume = 1u << 2,
  kNonPositivePressure = 1u << 3,
  kZeroShearRate = 1u << 4,
  kNonPositiveDensity = 1u << 5,
  kNonFiniteInput = 1u << 6,
};

struct FrictionSample {
  double n_grains = 0.0;    // N_p, flowing grains (double: may be a time average)
  double n_contacts = 0.0;  // N_c, contacts counted (each pair once)
  double n_sliding = 0.0;   // sliding contacts among N_c
  // Sums over the N_c contacts [energy/time]:
  double sum_gamma_n = 0.0;         // normal viscous dissipation
  double sum_gamma_s_paper = 0.0;   // |F_t||v_t| over sliding contacts
  double sum_gamma_s_actual = 0.0;  // -F_t.v_t over sliding contacts
  double sum_gamma_t_damp = 0.0;    // tangential damping, sticking contacts
  double solid_volume = 0.0;  // V_s [length^3]
  double volume = 0.0;        // V [length^3]
  double branch_force[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // sum l_a f_b [force length]
  double shear_rate = 0.0;    // gammadot = du_x/dy [1/time], > 0 for top moving +x
  double density = 0.0;       // grain density rho [mass/length^3]
  double sum_stick_power = 0.0;  // sticking-spring work rate -F_t^spring . v_t [energy/time]
  // rolling resistance (contact_power.h): Gamma_r, the dissipation of the
  // rolling torques at their limit, and the work of the rolling springs below
  // it [energy/time]; 0 without a rolling model
  double sum_gamma_r = 0.0;
  double sum_roll_spring_power = 0.0;
  double sum_gamma_p = 0.0;  // hooke/hysteresis's plastic loss [energy/time]; 0 for the other laws
  double sum_gamma_r_visc = 0.0;  // the epsd models' rolling dashpot [energy/time]; 0 for the others
  // LAMMPS granular's twisting torques: at the limit, the dashpot, the spring's work [energy/time]; else 0
  double sum_gamma_tw = 0.0, sum_gamma_tw_visc = 0.0, sum_twist_spring_power = 0.0;
  double sum_gamma_jkr = 0.0;  // jkr's pull-off losses [energy/time]; else 0
  // Kinetic stress sum m v' v' / V of the volume the stress averages over,
  // compressive-positive (kinetic_stress.h) [force/area]; 0 if not measured.
  double kinetic_stress[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

struct FrictionQuantities {
  unsigned status = kFrictionOk;
  double d = 0.0;             // N_p (4/3) pi d^3 / 8 = V_s [length]
  double phi = 0.0;           // V_s / V
  double sigma[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // sum l f / V, compressive-positive
  double pressure = 0.0;      // sigma_yy [force/area]
  double z = 0.0;             // 2 N_c / N_p
  double inertial_number = 0.0;  // |gammadot| d / sqrt(sigma_yy / rho)
  double gamma_tilde = 0.0;      // pi d^2 sigma_yy^1.5 / (3 sqrt(rho)) [energy/time]
  double zphi_over_i = 0.0;
  // Per-contact means over all N_c contacts [energy/time]
  double mean_gamma_n = 0.0, mean_gamma_s_paper = 0.0, mean_gamma_s_actual = 0.0,
         mean_gamma_t_damp = 0.0;
  double mean_gamma_s_paper_sliding = 0.0;  // sum_s_paper / n_sliding (0 if none)
  double sliding_fraction = 0.0;            // n_sliding / N_c
  double total_dissipation = 0.0;           // sum_n + sum_s_actual + sum_t_damp + sum_gamma_r + sum_gamma_p + sum_gamma_r_visc + sum_gamma_tw + sum_gamma_tw_visc [energy/time]
  double total_dissipation_paper = 0.0;     // sum_n + sum_s_paper
  // Eq. 9 terms and Eq. 6 sums
  double mu_n = 0.0, mu_s_paper = 0.0, mu_s_actual = 0.0, mu_t_damp = 0.0;
  double mu_eq6_paper = 0.0;   // mu_n + mu_s_paper (the paper's Eq. 8)
  double mu_eq6_actual = 0.0;  // mu_n + mu_s_actual
  double mu_eq6_all = 0.0;     // mu_n + mu_s_actual + mu_t_damp: all dissipation
  double mu_eq4 = 0.0;         // total_dissipation / (sigma_yy |gammadot| V) = mu_eq6_all + the rolling dissipation's
  double mu_stress = 0.0;      // Eq. 7, -sigma_yx sgn(gammadot) / sigma_yy
  double shear_stress = 0.0;   // mu_stress sigma_yy: contact shear stress, > 0 in the sense of shearing
  // Eq. 4 with all the work of the contact forces on the relative motion,
  // total_dissipation + sum_stick_power + sum_roll_spring_power (the energy
  // balance of LIGGGHTS' non-conservative incremental springs), over
  // sigma_yy |gammadot| V.
  double mu_eq4_work = 0.0;
  // Eq. 9's term of the rolling resistance: all the work of its torques,
  // (Z phi / I) (sum_gamma_r + sum_roll_spring_power + sum_gamma_r_visc) / N_c / Gamma~
  double mu_r = 0.0;
  // Eq. 9's term of the plastic loss (hooke/hysteresis): (Z phi / I) sum_gamma_p / N_c / Gamma~
  double mu_plastic = 0.0;
  // (Z phi / I) (sum_gamma_tw + sum_gamma_tw_visc + sum_twist_spring_power) / N_c / Gamma~
  double mu_twist = 0.0;
  // Total stress = contact + kinetic (sigma + kinetic_stress).
  double pressure_kinetic = 0.0, shear_kinetic = 0.0;  // kinetic sigma_yy, -sigma^k_yx sgn(gammadot)
  double pressure_total = 0.0, shear_total = 0.0;
  double mu_total = 0.0;      // shear_total / pressure_total (0 if pressure_total <= 0)
  double mu_eq4_total = 0.0;  // the work of mu_eq4_work over pressure_total |gammadot| V
};

// -sigma_yx sgn(gammadot) (sgn(0) := +1): a compressive-positive stress
// tensor's shear component, positive in the sense of shearing.
double shear_in_flow_sense(const double sigma[3][3], double shear_rate);

FrictionQuantities friction_quantities(const FrictionSample& s);

}  // namespace friction
