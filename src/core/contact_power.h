// Dissipation rates of one contact with the integrator's energy bookkeeping.
//
// Velocity Verlet applies the force F of the pass at x(t+dt) in two half kicks,
// v(t+dt/2) -> v(t+dt) -> v(t+3dt/2); the kinetic energy they change is
// F . v(t+dt) dt exactly (v(t+dt) is the mean of the two half-step
// velocities). Rates built from the force pass's half-step velocity differ
// from that by a term of first order in dt. So the forces, the sliding state
// and the contact geometry are taken from the force pass
// (contact_law.h) and the rates are F . v at the full step:
// Gamma_n = -F_n^v . v_n,  Gamma_s = -F_t . v_t (actual) or |F_t| |v_t|
// (paper) for sliding contacts, Gamma_t = -F_t^damp . v_t; the rolling
// torque's power P_r = t . (w_i - w_j) (contact_rolling.h) is Gamma_r, the
// rolling dissipation, when the torque is at its limit, else the rolling
// spring's work. How well they
// close the energy balance is measured by tests/liggghts/
// test_dissipation_collision.py (sliding and head-on collisions) and
// test_dissipation_shear.py (dense shear).
#pragma once

#include "contact_law.h"

namespace friction {

// What the rates need from the force pass [SI-consistent units, on i].
struct ContactForces {
  double en[3] = {0, 0, 0};      // unit normal j -> i
  double fn_viscous = 0.0;       // non-elastic normal force along en [force]
  double f_t[3] = {0, 0, 0};     // tangential force [force]
  double f_t_damp[3] = {0, 0, 0};  // its tangential-damping part (sticking contacts) [force]
  double cri = 0.0, crj = 0.0;   // contact radii r - deltan/2 (LIGGGHTS' lever arms for spin) [length]
  bool sliding = false;
  double t_roll[3] = {0, 0, 0};  // the rolling model's t: -t on i, +t on j [force length]
  double t_roll_damp[3] = {0, 0, 0};  // its dashpot's part (epsd, epsd3 below the limit) [force length]
  bool roll_at_limit = false;    // the rolling torque at its limit (contact_rolling.h)
  double plastic_slope = 0.0;    // hooke/hysteresis: Gamma_p = max(0, plastic_slope d(deltan)/dt) [force]
  bool has_roll = false;         // a rolling model: t_roll and the rolling rates are computed
  // a twisting model: t_twist en on i, -t_twist en on j, its dashpot's part, at its limit [force length]
  double t_twist = 0.0, t_twist_damp = 0.0;
  bool twist_at_limit = false, has_twist = false;
};

ContactForces contact_forces(const ContactInput& in, const ContactForcePass& c);
// A wall contact (wall_law_force_pass): the grain is i, the wall j (no spin,
// crj = 0); its rates are contact_rates(f, v_i, v_wall, omega_i, 0) with the
// wall's velocity at the contact.
ContactForces wall_contact_forces(const WallContactInput& in, const ContactForcePass& c);

struct ContactRates {
  double gamma_n = 0.0;         // -F_n^v . v_n [energy/time]
  double gamma_s_paper = 0.0;   // sliding: |F_t| |v_t|
  double gamma_s_actual = 0.0;  // sliding: -F_t . v_t
  double gamma_t_damp = 0.0;    // sticking: -F_t^damp . v_t
  // sticking: -(F_t - F_t^damp) . v_t, the work rate of the tangential spring
  // on the relative motion. For a conservative spring this would be the rate of
  // change of its energy and average to zero; LIGGGHTS' incremental spring
  // (stiffness kt ~ sqrt(deltan), history projected every step) is not
  // conservative, and the mean of this term is the energy it loses.
  double sticking_spring_power = 0.0;
  // the rolling torque's power t . (w_i - w_j): at the limit, Gamma_r (all
  // dissipated: cdt always, epsd2 when capped) ...
  double gamma_r = 0.0;
  // ... else the work of epsd2's spring (not a potential either: its mean is
  // the energy the spring loses) [energy/time]
  double roll_spring_power = 0.0;
  // hooke/hysteresis's plastic loss: the hysteretic force's power less the
  // rate of its stored energy on the loading and adhesive branches, >= 0
  // (contact_normal.h, hysteresis_force); 0 for the other laws
  // the epsd models' rolling dashpot below the limit, t_damp . (w_i - w_j) >= 0
  double gamma_r_visc = 0.0;
  double gamma_p = 0.0;
  // a twisting model's torque, its power -t_twist (w_i - w_j) . en: at the
  // limit all of it is dissipated (gamma_tw); below it, the dashpot's part
  // (gamma_tw_visc >= 0) and the spring's work (twist_spring_power) [energy/time]
  double gamma_tw = 0.0, gamma_tw_visc = 0.0, twist_spring_power = 0.0;
};

// The contact's torques on i and j [force length]: the tangential force's,
// -cr (en x F_t) on each (levers cri, crj: the contact point sits at -cri en
// from i and +crj en from j, where -F_t acts), and the rolling model's, -t on
// i and +t on j (pair_gran_base.h, tangential_model_*.h, rolling_model_*.h).
// For a wall contact torque_j is not a grain's.
void contact_torques(const ContactForces& f, double torque_i[3], double torque_j[3]);

// Velocities and spins of i and j at the full step t+dt.
ContactRates contact_rates(const ContactForces& f, const double v_i[3], const double v_j[3],
                           const double omega_i[3], const double omega_j[3]);

// The rates at the velocities the force pass saw (in's):
// contact_rates(contact_forces(in, c), in.v_i, in.v_j, in.omega_i, in.omega_j);
// all 0 when the grains do not touch.
ContactRates rates_at_force_pass(const ContactInput& in, const ContactForcePass& c);
ContactRates wall_rates_at_force_pass(const WallContactInput& in, const ContactForcePass& c);

// The power a wall puts into the grain through the contact, F . v_wall
// [energy/time]: with the contact's work on the relative motion (its
// dissipation and spring work, at v_i - v_wall) it makes the force's power on
// the grain, F . v_i. 0 for a wall at rest.
double wall_power_input(const ContactForcePass& c, const double v_wall[3]);

}  // namespace friction
