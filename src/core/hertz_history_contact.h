// One sphere-sphere contact of LIGGGHTS 3.8
//   pair_style gran model hertz/stiffness tangential history
// re-evaluated after the force pass, engine-independent. Its per-contact
// dissipation rates (Hurley & Andrade 2015, Eqs. 8-9) are contact_rates of
// contact_power.h.
//
// Formulas and their order follow surface_model_default.h,
// normal_model_hertz_stiffness.h, tangential_model_history.h and
// pair_gran_base.h (sphere-sphere branch, no wall, no coarse graining):
//
//   delta = x_i - x_j,  r = |delta|,  en = delta / r    (en points from j to i)
//   deltan = (rad_i + rad_j) - r > 0                    (overlap)
//   vr = v_i - v_j,  vn = vr . en                       (vn < 0: approaching)
//   vt = vr - vn en
//   cr_i = rad_i - deltan/2,  cr_j = rad_j - deltan/2,  wr = (cr_i w_i + cr_j w_j) / r
//   vtr = vt - wr x delta = vt - (cr_i w_i + cr_j w_j) x en : the velocity of
//         i's contact point relative to j's (tangential, spin included)
//   polyhertz = sqrt(reff deltan), reff = rad_i rad_j / (rad_i + rad_j)
//   kn = polyhertz k_n / nktv2p,  kt = polyhertz k_t / nktv2p
//   gamman = polyhertz meff gamma_n,  gammat = polyhertz meff gamma_t (0 if damping off)
//   Fn = kn deltan - gamman vn   (scalar along en, > 0 repulsive); limitForce: Fn >= 0
//   Ft = -kt shear; if kt|shear| > mu|Fn|: Ft *= mu|Fn| / (kt|shear|)   (sliding)
//                   else                    Ft -= gammat vtr            (sticking)
//
// The history `shear` passed in is the value LIGGGHTS stored after this step's
// increment (vtr dt), projection onto the tangent plane and Coulomb rescaling
// (shear = -Ft/kt). The rescaling makes kt|shear| = mu|Fn| to round-off, so the
// test `kt|shear| > mu|Fn|` is ambiguous afterwards; sliding is detected as
//   kt|shear| >= mu|Fn| (1 - eps)
// (see kSlidingEps). The cap is re-applied in the sliding branch, which is
// idempotent after a rescale (ratio = 1 to round-off) and reproduces LIGGGHTS
// when the history was not updated (shearupdate = 0, e.g. the setup pass).
//
// The velocities must be those the force pass saw (in velocity Verlet, the
// half-step v, w of post_force), not the end-of-step ones: Fn, hence the cap
// mu|Fn| and the sliding test, depend on vn.
//
// Units: any consistent set (si: m, kg, s). k_n, k_t [force/length^2 * nktv2p],
// gamma_n, gamma_t [1/(time length^0.5)], so that kn [force/length],
// gamman [mass/time]. Forces and velocities below are on/of i relative to j.
#pragma once

namespace friction {

struct HertzHistoryParams {
  double k_n = 0.0;      // normal stiffness (force/area, LIGGGHTS "kn")
  double k_t = 0.0;      // tangential stiffness (force/area, "kt")
  double gamma_n = 0.0;  // normal damping ("gamman"), multiplied by polyhertz meff
  double gamma_t = 0.0;  // tangential damping ("gammat")
  double mu = 0.0;       // interparticle friction coefficient ("coefficientFriction")
  bool tangential_damping = true;  // LIGGGHTS default: on
  bool limit_force = false;        // LIGGGHTS default: off
  double nktv2p = 1.0;             // force->nktv2p, 1 for units si
};

struct HertzContactInput {
  double delta[3] = {0, 0, 0};  // x_i - x_j (minimum image) [length]
  double radi = 0.0, radj = 0.0;  // radii [length]
  double mi = 0.0, mj = 0.0;      // masses [mass]; meff = mi mj / (mi + mj)
  double v_i[3] = {0, 0, 0}, v_j[3] = {0, 0, 0};          // [length/time]
  double omega_i[3] = {0, 0, 0}, omega_j[3] = {0, 0, 0};  // [1/time]
  double shear[3] = {0, 0, 0};  // stored history of pair (i,j) [length]; (j,i) holds -shear
};

// Relative tolerance of the after-the-fact sliding test. A rescaled history
// sits at kt|shear| / (mu|Fn|) = 1 within a few ulp (~1e-16), far inside the
// band. A sticking contact has kt|shear| <= mu|Fn|; it is misread as sliding
// only if the ratio, a continuous function of the state, falls in [1-eps, 1]:
// a band of probability O(eps) that shrinks to the measure-zero set
// {ratio = 1} as eps -> 0. With tangential damping off, Ft is the same in
// both readings there; only the Gamma_s bookkeeping changes.
constexpr double kSlidingEps = 1e-9;

// The force pass: the forces, the sliding state and the contact geometry
// (compute dissipation calls this once per contact and sample; the rates are
// contact_rates of contact_power.h, at the force pass's own velocities
// rates_at_force_pass there).
struct HertzForcePass {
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
  // Dissipation is -fn_viscous vn: the rate of loss of kinetic plus Hertz
  // elastic energy (kn deltan = dU/d(deltan), d(deltan)/dt = -vn).
  double fn, fn_elastic, fn_viscous;
  bool force_limited;
  double f_t[3];            // tangential force on i [force]
  bool sliding;
};
// Leaves every field but in_contact uninitialised when there is no contact.
HertzForcePass hertz_history_force_pass(const HertzContactInput& in, const HertzHistoryParams& p,
                                        double sliding_eps = kSlidingEps);

// Hertz normal elastic energy of a contact, U_n = integral of k_n sqrt(reff) s^{3/2} ds
// = 0.4 F_el deltan [energy]. (The tangential spring's energy is not a
// potential: its work is the sticking-spring power, contact_power.h.)
inline double hertz_elastic_energy(const HertzForcePass& c) { return 0.4 * c.fn_elastic * c.deltan; }

// Total force of the contact on i, fn en + f_t [force]; -out on j. 0 when
// the grains do not touch.
inline void total_force(const HertzForcePass& c, double out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = c.in_contact ? c.fn * c.en[k] + c.f_t[k] : 0.0;
}

}  // namespace friction
