// One sphere-sphere contact of LIGGGHTS 3.8's `pair_style gran model N
// tangential T [cohesion C] [rolling_friction R]` (N: hertz/stiffness, hertz,
// hooke, hooke/stiffness; T: history, no_history; C: off, sjkr, sjkr2
// (contact_cohesion.h); R: off, cdt, epsd2 (contact_rolling.h); surface
// default) re-evaluated
// after the force pass, engine-independent; and one contact of a grain with a
// `fix wall/gran` wall of the same laws (wall_law_force_pass, below). Its per-contact dissipation rates
// (Hurley & Andrade 2015, Eqs. 8-9) are contact_rates of contact_power.h.
//
// Formulas and their order follow surface_model_default.h, the normal model's
// header (contact_normal.h), the tangential model's (contact_tangential.h) and
// pair_gran_base.h (sphere-sphere branch, no wall, no coarse graining):
//
//   delta = x_i - x_j,  r = |delta|,  en = delta / r    (en points from j to i)
//   deltan = (rad_i + rad_j) - r > 0                    (overlap)
//   vr = v_i - v_j,  vn = vr . en                       (vn < 0: approaching)
//   vt = vr - vn en
//   cr_i = rad_i - deltan/2,  cr_j = rad_j - deltan/2,  wr = (cr_i w_i + cr_j w_j) / r
//   vtr = vt - wr x delta = vt - (cr_i w_i + cr_j w_j) x en : the velocity of
//         i's contact point relative to j's (tangential, spin included)
//   reff = rad_i rad_j / (rad_i + rad_j),  meff = m_i m_j / (m_i + m_j)
//   kn, kt, gamman, gammat: the normal model's (contact_normal.h)
//   Fn = kn deltan - gamman vn   (scalar along en, > 0 repulsive); limitForce: Fn >= 0
//   Ft: the tangential model's (contact_tangential.h)
//
// The velocities must be those the force pass saw (in velocity Verlet, the
// half-step v, w of post_force), not the end-of-step ones: Fn, hence the cap
// mu|Fn| and the sliding test, depend on vn.
//
// The law of a type pair is a ContactLaw (a small struct: the two model
// enums and the coefficients); contact_force_pass() switches on the pair of
// models once per contact and runs the kernel of that combination, whose
// arithmetic has no further law test. hertz/stiffness + history, the paper's
// law, is hertz_history_force_pass.
#pragma once

#include "contact_cohesion.h"
#include "contact_normal.h"
#include "contact_rolling.h"
#include "contact_tangential.h"

namespace friction {

// The law of one type pair: which models, and their coefficients as LIGGGHTS
// reads them for the pair (fix property/global ... peratomtypepair or the
// per-type material constants mixed as contact_normal.h says).
struct ContactLaw {
  NormalLaw normal = NormalLaw::kHertzStiffness;
  TangentialLaw tangential = TangentialLaw::kHistory;
  // hertz/stiffness: "kn" "kt" [force/area], "gamman" "gammat" [1/(time length)];
  // hooke/stiffness: "kn" "kt" [force/length], "gamman" "gammat" [1/time]
  double k_n = 0.0, k_t = 0.0, gamma_n = 0.0, gamma_t = 0.0;
  // hertz, hooke: Y*, G* (from youngsModulus, poissonsRatio) [force/area]
  double y_eff = 0.0, g_eff = 0.0;
  double beta = 0.0;      // hertz: restitution_beta(coefficientRestitution)
  double log_e = 0.0;     // hooke: ln(coefficientRestitution)
  double char_vel = 0.0;  // hooke: characteristicVelocity [length/time]
  // hooke/hysteresis (contact_normal.h, hysteresis_force): "coefficientMaxElasticStiffness",
  // "coefficientAdhesionStiffness", "coefficientPlasticityDepth" (peratomtypepair)
  double k2max_ratio = 1.0, kc_ratio = 0.0, phi_f = 0.0;
  double mu = 0.0;        // interparticle friction coefficient ("coefficientFriction")
  bool tangential_damping = true;  // LIGGGHTS default: on
  bool limit_force = false;        // LIGGGHTS default: off
  double nktv2p = 1.0;             // force->nktv2p, 1 for units si
  // rolling resistance (contact_rolling.h): the model, its coefficient
  // ("coefficientRollingFriction") and its setting torsionTorque (cdt)
  RollingLaw rolling = RollingLaw::kOff;
  double mu_r = 0.0;
  // epsd, epsd3: "coefficientRollingViscousDamping" (peratomtypepair), epsd3's
  // "rollingStiffness" (scalar), and the inertia factor (1.4; 1.5 in 2D)
  double roll_visc = 0.0, roll_stiffness = 0.0, roll_inertia_factor = 1.4;
  bool torsion_torque = false;
  // cohesion (contact_cohesion.h): the model, "cohesionEnergyDensity"
  // [energy/volume] and its setting tangential_reduce
  CohesionLaw cohesion = CohesionLaw::kOff;
  double cohesion_k = 0.0;
  bool tangential_reduce = false;
};

// "model hooke tangential no_history" etc.
const char* describe(const ContactLaw& law, char* buf, int size);

struct ContactInput {
  double delta[3] = {0, 0, 0};  // x_i - x_j (minimum image) [length]
  double radi = 0.0, radj = 0.0;  // radii [length]
  double mi = 0.0, mj = 0.0;      // masses [mass]; meff = mi mj / (mi + mj)
  double v_i[3] = {0, 0, 0}, v_j[3] = {0, 0, 0};          // [length/time]
  double omega_i[3] = {0, 0, 0}, omega_j[3] = {0, 0, 0};  // [1/time]
  // stored history of pair (i,j) [length]; (j,i) holds -shear. Unused by
  // no_history, and must be 0 there (contact_forces reads it).
  double shear[3] = {0, 0, 0};
  // epsd2's stored rolling torque of pair (i,j) (LIGGGHTS' r_torque_old)
  // [force length]; 0 for the other rolling models.
  double roll_history[3] = {0, 0, 0};
  // hooke/hysteresis: the largest overlap so far, as stored ("deltaMax") [length]
  double normal_history = 0.0;
  // LAMMPS pair_style granular's twisting history (the twist angle) [1]; else 0
  double twist_history = 0.0;
  // LAMMPS pair_style granular's touch flag of the pair after the force pass
  // (jkr: in contact from touching until pull-off, at a negative overlap)
  bool touch = false;
};

// One contact of a grain with a `fix wall/gran` wall (primitive or mesh), as
// LIGGGHTS' wall resolved it in the force pass (fix_wall_gran.cpp,
// post_force_primitive and post_force_mesh: PrimitiveWall::resolveContact or
// TriMesh::resolveTriSphereContactBary give the distance d to the wall and
// the vector from the grain's centre to its closest point on the wall).
struct WallContactInput {
  // from the wall's closest point to the grain's centre (LIGGGHTS' sidata.delta,
  // the negated vector the geometry returns), |delta| = radi - overlap [length]
  double delta[3] = {0, 0, 0};
  double overlap = 0.0;  // radi - d (LIGGGHTS' sidata.deltan as passed); a contact when >= 0 [length]
  double radi = 0.0;     // the grain's radius: R* of a wall contact [length]
  double mi = 0.0;       // the grain's mass: m* of a wall contact [mass]
  double v_i[3] = {0, 0, 0}, omega_i[3] = {0, 0, 0};  // the grain's [length/time, 1/time]
  // the wall's velocity at the contact: primitive walls' `shear`, mesh nodes'
  // velocities interpolated at the contact point (fix move/mesh) [length/time]
  double v_wall[3] = {0, 0, 0};
  double shear[3] = {0, 0, 0};  // the contact's stored history (tangential history; 0 for no_history) [length]
  double roll_history[3] = {0, 0, 0};  // epsd2's stored rolling torque [force length]; else 0
  double normal_history = 0.0;  // hooke/hysteresis's stored largest overlap ("deltaMax") [length]
  double twist_history = 0.0;   // LAMMPS pair_style granular's wall twisting history [1]; else 0
  // LAMMPS fix wall/gran granular jkr: the wall's touch flag (its history
  // slot 0) after the force pass (in contact from touching until the break)
  bool touch = false;
};

// The force pass: the forces, the sliding state and the contact geometry
// (compute dissipation calls this once per contact and sample; the rates are
// contact_rates of contact_power.h, at the force pass's own velocities
// rates_at_force_pass there).
struct ContactForcePass {
  bool in_contact = false;  // rsq < radsum^2
  double en[3];             // unit normal, j -> i
  double deltan;            // overlap [length], > 0
  double vn;                // (v_i - v_j) . en [length/time], < 0 approaching
  double vtr[3];            // contact-point tangential velocity [length/time]
  double kn, kt;            // [force/length]
  double gamman, gammat;    // [mass/time]
  // Normal force on i along en [force]: fn = fn_elastic + fn_viscous.
  // fn_elastic = kn deltan; fn_viscous = -gamman vn, or -kn deltan when
  // limitForce clipped fn to 0 (force_limited): the part that is not elastic.
  // Dissipation is -fn_viscous vn: the rate of loss of kinetic plus elastic
  // energy (kn deltan = dU/d(deltan) for every law here, d(deltan)/dt = -vn).
  double fn, fn_elastic, fn_viscous;
  bool force_limited;
  // the cohesion model's attractive force along en (<= 0) and its potential
  // energy (<= 0); 0 without cohesion. It is not in fn (the normal model's).
  double fn_cohesion = 0.0, cohesion_energy = 0.0;
  // hooke/hysteresis (contact_normal.h, HysteresisForce): fn_elastic is the
  // hysteretic force, its stored energy is hysteresis_energy (not 0.5
  // fn_elastic deltan) and its plastic loss plastic_slope d(deltan)/dt; 0 for
  // the other laws. LAMMPS pair_style granular (lammps_granular.h), whose
  // type pairs may mix laws, gives each contact's stored elastic energy in
  // hysteresis_energy too (its elastic factor is 0).
  double hysteresis_energy = 0.0, plastic_slope = 0.0;
  double f_t[3];            // tangential force on i [force]
  bool sliding;
  // the rolling model's torque (contact_rolling.h: -roll.t on i, +roll.t on
  // j); all 0 without a rolling model (has_roll false)
  RollingTorque roll;
  bool has_roll = false;
  // a twisting model (LAMMPS pair_style granular: twisting marshall or sds):
  // the torque t_twist en on i, -t_twist en on j [force length]; t_twist_damp
  // its dashpot's part (below the limit); at the limit the twisting friction
  // slips. All 0 without one (has_twist false).
  double t_twist = 0.0, t_twist_damp = 0.0;
  bool twist_at_limit = false, has_twist = false;
};

// The kernel of one combination of models (instantiated for each in
// contact_law.cpp). Leaves every field but in_contact uninitialised when
// there is no contact. X = false: a kernel without the cohesion and rolling
// models (their fields stay 0), for a law that has neither (contact_kernel
// chooses it; the same numbers, fewer instructions).
template <NormalLaw N, TangentialLaw T, bool X = true>
ContactForcePass law_force_pass(const ContactInput& in, const ContactLaw& p, double sliding_eps);

// The wall contact under the wall's law (fix_wall_gran_base.h,
// Granular::compute_force, and the models' wall branches): r = radi - overlap,
// en = delta / r (from the wall to the grain), the wall moving at v_wall and
// not spinning, R* = radi, m* = mi, the grain's spin lever radi - overlap/2,
// then the models' formulas as for two spheres. The force acts on the grain
// alone. Leaves every field but in_contact uninitialised when overlap < 0.
template <NormalLaw N, TangentialLaw T, bool X = true>
ContactForcePass wall_law_force_pass(const WallContactInput& in, const ContactLaw& p, double sliding_eps);

// The paper's law, hertz/stiffness + tangential history.
inline ContactForcePass hertz_history_force_pass(const ContactInput& in, const ContactLaw& p,
                                                 double sliding_eps = kSlidingEps) {
  return law_force_pass<NormalLaw::kHertzStiffness, TangentialLaw::kHistory>(in, p, sliding_eps);
}

template <NormalLaw N>
inline ContactForcePass tangential_dispatch(const ContactInput& in, const ContactLaw& p, double sliding_eps) {
  return p.tangential == TangentialLaw::kHistory ? law_force_pass<N, TangentialLaw::kHistory>(in, p, sliding_eps)
                                                 : law_force_pass<N, TangentialLaw::kNoHistory>(in, p, sliding_eps);
}

// The kernel of the law's models, for a caller that evaluates many contacts of
// one law (compute dissipation: chosen once per run, no law test per contact).
using ContactKernel = ContactForcePass (*)(const ContactInput& in, const ContactLaw& p, double sliding_eps);
ContactKernel contact_kernel(const ContactLaw& p);

using WallContactKernel = ContactForcePass (*)(const WallContactInput& in, const ContactLaw& p, double sliding_eps);
WallContactKernel wall_contact_kernel(const ContactLaw& p);

// The force pass of the law's models: one switch, then that kernel.
inline ContactForcePass contact_force_pass(const ContactInput& in, const ContactLaw& p,
                                           double sliding_eps = kSlidingEps) {
  switch (p.normal) {
    case NormalLaw::kHertz: return tangential_dispatch<NormalLaw::kHertz>(in, p, sliding_eps);
    case NormalLaw::kHooke: return tangential_dispatch<NormalLaw::kHooke>(in, p, sliding_eps);
    case NormalLaw::kHookeStiffness: return tangential_dispatch<NormalLaw::kHookeStiffness>(in, p, sliding_eps);
    case NormalLaw::kHookeHysteresis: return tangential_dispatch<NormalLaw::kHookeHysteresis>(in, p, sliding_eps);
    case NormalLaw::kHertzStiffness: break;
  }
  return tangential_dispatch<NormalLaw::kHertzStiffness>(in, p, sliding_eps);
}

// Elastic energy of the normal spring of a contact [energy]: Hertz laws
// 0.4 F_el deltan (the integral of K s^{3/2} ds), Hooke laws 0.5 F_el deltan.
// (The tangential spring's energy is not a potential: its work is the
// sticking-spring power, contact_power.h.)
inline double hertz_elastic_energy(const ContactForcePass& c) { return hertz_spring_energy(c.fn_elastic, c.deltan); }
inline double hooke_elastic_energy(const ContactForcePass& c) { return hooke_spring_energy(c.fn_elastic, c.deltan); }
// hooke/hysteresis: the force pass's hysteresis_energy (its factor below is 0).
inline double elastic_energy(NormalLaw law, const ContactForcePass& c) {
  if (law == NormalLaw::kHookeHysteresis) return c.hysteresis_energy;
  return normal_law_exponent(law) == 1.5 ? hertz_elastic_energy(c) : hooke_elastic_energy(c);
}
// The same as a factor: elastic_energy(law, c) = elastic_energy_factor(law) F_el deltan
// (0.4 or 0.5), for sums over many contacts of one law.
inline double elastic_energy_factor(NormalLaw law) {
  ContactForcePass unit;
  unit.fn_elastic = unit.deltan = 1.0;
  return elastic_energy(law, unit);
}

// Total force of the contact on i, fn en + fn_cohesion en + f_t [force] (in
// the order LIGGGHTS adds them); -out on j. 0 when the grains do not touch.
inline void total_force(const ContactForcePass& c, double out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = c.in_contact ? c.fn * c.en[k] + c.fn_cohesion * c.en[k] + c.f_t[k] : 0.0;
}

}  // namespace friction
