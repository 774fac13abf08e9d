// One contact of LAMMPS' `pair_style granular` (GRANULAR package, LAMMPS 29
// Sep 2021 update 2 as packaged by Debian 12), re-evaluated after the force
// pass, engine-independent, for one type pair's sub-models; it returns the
// ContactForcePass of the other kernels (contact_law.h), with the rolling
// torque in `roll` and the twisting torque in `t_twist`, so the rates
// (contact_power.h) and everything after them are shared.
//
// Reproduces PairGranular::compute() (src/GRANULAR/pair_granular.cpp) in its
// order, for the sub-models
//   normal:     hooke, hertz, hertz/material, dmt, jkr (a contact while the
//               pair's touch flag is set: ContactInput::touch)
//   damping:    velocity, mass_velocity, viscoelastic, tsuji
//   tangential: linear_nohistory, linear_history, mindlin, mindlin_rescale,
//               mindlin/force, mindlin_rescale/force
//   rolling:    sds;  twisting: marshall, sds;  limit_damping.
// With n = delta / r, deltan = R_i + R_j - r, Reff = R_i R_j / (R_i + R_j),
// a = sqrt(deltan Reff):
//   Fne  = E deltan (hooke), E a deltan (hertz, hertz/material), E a deltan
//          - 4 pi coh Reff (dmt); E = normal_coeffs[0]
//   damp = eta_n x: x = 1, meff, a meff, sqrt(meff knfac) (velocity, mass_velocity,
//          viscoelastic, tsuji), knfac = E (hooke) or E a; Fntot = Fne - damp vn;
//          limit_damping: Fntot >= 0
//   Fncrit = |Fntot|, dmt: |Fne + 8 pi coh Reff|; the Coulomb limit mu_t Fncrit
//   tangential (vtr from the full radii, as there): spring k_t xi (k_t a for
//          the mindlin models) or the stored force (the /force models), minus
//          the damping eta_t damp vtr, capped at mu_t Fncrit (LAMMPS' rescale
//          of the stored history reproduces the capped force, so the cap is
//          re-applied, idempotent); linear_nohistory: -min(mu_t Fncrit,
//          damp_t |vtr|) vtr/|vtr|
//   rolling sds: vrl = Reff (w_i - w_j) x n, fr = -k_r psi - eta_r vrl capped
//          at mu_r Fncrit, torque Reff n x fr on i (minus on j)
//   twisting: w_t = (w_i - w_j) . n, M = -k_tw phi - eta_tw w_t capped at
//          mu_tw Fncrit (marshall: k_tw = k_t a^2 / 2, eta_tw = damp_t a^2 / 2,
//          mu_tw = 2 a mu_t / 3), torque M n on i (minus on j)
// The tangential torque's lever arm is R - deltan/2 (as LIGGGHTS'), so the
// default contact_forces() lever arms are LAMMPS' for the rates.
//
// The stored history is read after LAMMPS' update of the step (increment,
// projection, mindlin_rescale's unloading rescale: all applied in place), so
// it is used as stored. Energies: hysteresis_energy holds the contact's
// stored elastic energy, 0.5 Fne_el deltan (hooke) or 0.4 Fne_el deltan
// (the Hertz laws); dmt's adhesion -4 pi coh Reff is fn_cohesion, with its
// potential fn_cohesion deltan in cohesion_energy.
#pragma once

#include "contact_law.h"
#include "lammps_gran_classic.h"

namespace friction {

// The sub-models, in the order of pair_granular.cpp's enums.
enum class GranularNormal { kHooke, kHertz, kHertzMaterial, kDmt, kJkr };
enum class GranularDamping { kVelocity, kMassVelocity, kViscoelastic, kTsuji, kNone /* walls only */ };
enum class GranularTangential {
  kLinearNoHistory, kLinearHistory, kMindlin, kMindlinRescale, kMindlinForce, kMindlinRescaleForce
};
enum class GranularTwist { kNone, kSds, kMarshall };

const char* granular_normal_name(GranularNormal m);
const char* granular_tangential_name(GranularTangential m);

// One type pair's sub-models and coefficients as PairGranular holds them
// after init_one (mixed), and where the contact history keeps what.
struct GranularParams {
  GranularNormal normal = GranularNormal::kHooke;
  GranularDamping damping = GranularDamping::kViscoelastic;
  GranularTangential tangential = GranularTangential::kLinearNoHistory;
  bool roll = false;  // rolling sds
  GranularTwist twist = GranularTwist::kNone;
  bool limit_damping = false;
  double normal_coeffs[4] = {0, 0, 0, 0};  // E (or 4/3 E* for the material laws), eta_n, poisson, coh
  double tangential_coeffs[3] = {0, 0, 0};  // k_t, x_gamma_t (eta_t over the normal damping), mu_t
  double roll_coeffs[3] = {0, 0, 0};        // k_r, eta_r, mu_r
  double twist_coeffs[3] = {0, 0, 0};       // k_tw, eta_tw, mu_tw (sds)
  // PairGranular's global tangential_history: any type pair with a history
  // model (then a linear_nohistory pair would take the history branch; the
  // seam refuses that mix)
  bool tangential_history = false;
  bool force_history() const {
    return tangential == GranularTangential::kMindlinForce || tangential == GranularTangential::kMindlinRescaleForce;
  }
  bool mindlin() const {
    return tangential != GranularTangential::kLinearNoHistory && tangential != GranularTangential::kLinearHistory;
  }
};

// A pair contact (ContactInput's shear: the tangential history, its
// roll_history: the rolling one, its twist_history: the twist angle).
// Leaves every field but in_contact uninitialised when there is no contact.
ContactForcePass lammps_granular_force_pass(const ContactInput& in, const GranularParams& p, LammpsFrozen frozen = {},
                                            double sliding_eps = kSlidingEps);

// contact_forces() (lever arms R - deltan/2, as LAMMPS' torque) with a
// sticking contact's damping part -eta_t damp vtr as the force pass applied
// it (the /force models store the spring's force, not a displacement).
ContactForces lammps_granular_forces(const ContactInput& in, const ContactForcePass& c);

// JKR (E* = 3/4 normal_coeffs[0], coh = normal_coeffs[3]): the contact radius
// at formation (delta = 0, on the loading curve) and at pull-off (where the
// contact breaks, delta = -(a^2/R - 2 sqrt(pi coh a / E*))); the stored
// energy int F d(delta) from formation to a contact radius a, and at pull-off:
// the energy a JKR contact loses when it breaks [energy].
double jkr_formation_radius(double estar, double coh, double reff);
double jkr_pulloff_radius(double estar, double coh, double reff);
double jkr_energy(double a, double estar, double coh, double reff);
double jkr_pulloff_energy(const GranularParams& p, double reff);
// The contact radius at dR = overlap Reff on JKR's loading curve (LAMMPS'
// closed form; the larger root) [length].
double jkr_contact_radius(double dR, double estar, double coh, double reff);

// A jkr wall (`fix wall/gran ... granular jkr`, LAMMPS 20210929). Its rule
// (FixWallGran::post_force): with d = pulloff_distance(R), a^3 = 9 pi coh R /
// (4 E*) and d = a^2/R - 2 sqrt(pi coh a / E*) (R the grain's radius, not
// Reff, and R^1 where the pair has Reff^2: not the pull-off point), a grain
// is in contact while r <= R + d and, until its touch flag (history slot 0)
// is set, r <= R. So for d > 0 (R < 9/16 in the script's units) a contact
// forms at overlap 0 and breaks at overlap -d; for d < 0 it forms and breaks
// at overlap -d > 0. The stored energy of a wall contact counts from where
// it formed; the energy lost at a break is its stored energy at overlap -d
// (0 for d < 0: it breaks where it formed) [length, energy].
double lammps_wall_jkr_pulloff_distance(const GranularParams& p, double radius);
double lammps_wall_jkr_overlap_energy(const GranularParams& p, double radius, double rwall, double overlap);
double lammps_wall_jkr_formation_energy(const GranularParams& p, double radius, double rwall);
double lammps_wall_jkr_break_energy(const GranularParams& p, double radius, double rwall);

// A `fix wall/gran ... granular` wall contact (FixWallGran::granular):
// in.delta from the wall's contact point, Reff = R (flat, rwall 0) or R rwall
// / (R + rwall), meff the grain's mass, the wall without spin; a contact when
// |delta| <= R (jkr: while WallContactInput::touch, above). Its forces: the lever arm of the tangential torque is the
// full radius there.
ContactForcePass lammps_granular_wall_force_pass(const WallContactInput& in, const GranularParams& p, double rwall,
                                                 double sliding_eps = kSlidingEps);
ContactForces lammps_granular_wall_forces(const WallContactInput& in, const ContactForcePass& c);

}  // namespace friction
