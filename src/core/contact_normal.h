// The normal contact laws of LIGGGHTS 3.8's `pair_style gran model ...`:
// per contact, the stiffnesses and damping coefficients a model hands to the
// tangential model (LIGGGHTS' sidata.kn, kt, gamman, gammat), computed with
// the formulas and in the order of the installed headers named below, and
// the per-type-pair material constants built from fix property/global the
// way LIGGGHTS' MODEL_PARAMS creators build them. Stateless, engine-
// independent (no LIGGGHTS headers); the force Fn = kn deltan - gamman vn
// (limitForce: Fn >= 0) and its use are contact_law.h's.
//
// Units: any consistent set (si: m, kg, s). nktv2p is LIGGGHTS'
// force->nktv2p (1 for units si): kn and kt are divided by it after the
// damping is formed, as every model does.
#pragma once

#include <cmath>

namespace friction {

enum class NormalLaw { kHertzStiffness, kHertz, kHooke, kHookeStiffness, kHookeHysteresis };

// "hertz/stiffness", "hertz", "hooke", "hooke/stiffness", "hooke/hysteresis":
// LIGGGHTS' model names.
const char* normal_law_name(NormalLaw law);
// The law of a LIGGGHTS model name; false (and *law unchanged) for any other name.
bool normal_law_from_name(const char* name, NormalLaw* law);
// Elastic force exponent: Fn_el = K deltan^exponent (LIGGGHTS' stressStrainExponent()).
inline double normal_law_exponent(NormalLaw law) {
  return law == NormalLaw::kHertz || law == NormalLaw::kHertzStiffness ? 1.5 : 1.0;
}

// ---- per-type-pair material constants (MODEL_PARAMS::createYeff, createGeff,
// createCoeffRestLog, createBetaEff, LIGGGHTS 3.8 global_properties)
// Y* = 1 / ((1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j) from youngsModulus, poissonsRatio (peratomtype).
double effective_youngs_modulus(double y_i, double nu_i, double y_j, double nu_j);
// G* = 1 / (2 (2 - nu_i)(1 + nu_i)/Y_i + 2 (2 - nu_j)(1 + nu_j)/Y_j).
double effective_shear_modulus(double y_i, double nu_i, double y_j, double nu_j);
// beta = ln e / sqrt(ln^2 e + pi^2) from coefficientRestitution e (peratomtypepair); <= 0.
double restitution_beta(double e);

// What the models hand on [force/length, mass/time].
struct NormalCoefficients {
  double kn, kt, gamman, gammat;
};

// hertz/stiffness (normal_model_hertz_stiffness.h): k_n, k_t [force/area],
// gamma_n, gamma_t [1/(time length)], polyhertz = sqrt(reff deltan):
//   kn = polyhertz k_n, kt = polyhertz k_t, gamman = polyhertz meff gamma_n,
//   gammat = polyhertz meff gamma_t (0 without tangential damping).
inline NormalCoefficients hertz_stiffness_coefficients(double k_n, double k_t, double gamma_n, double gamma_t,
                                                       bool tangential_damping, double nktv2p, double reff,
                                                       double meff, double deltan) {
  const double polyhertz = std::sqrt(reff * deltan);
  NormalCoefficients c;
  c.kn = polyhertz * k_n;
  c.kt = polyhertz * k_t;
  c.gamman = polyhertz * meff * gamma_n;
  c.gammat = tangential_damping ? polyhertz * meff * gamma_t : 0.0;
  c.kn /= nktv2p;
  c.kt /= nktv2p;
  return c;
}

// hertz (normal_model_hertz.h): Y*, G*, beta of the type pair, sqrtval = sqrt(reff deltan):
//   Sn = 2 Y* sqrtval, St = 8 G* sqrtval, kn = 4/3 Y* sqrtval, kt = St,
//   gamman = -2 sqrt(5/6) beta sqrt(Sn meff), gammat = -2 sqrt(5/6) beta sqrt(St meff)
//   (0 without tangential damping).
inline NormalCoefficients hertz_coefficients(double y_eff, double g_eff, double beta, bool tangential_damping,
                                             double nktv2p, double reff, double meff, double deltan) {
  const double sqrtval = std::sqrt(reff * deltan);
  const double sn = 2. * y_eff * sqrtval;
  const double st = 8. * g_eff * sqrtval;
  constexpr double kSqrtFiveSixths = 0.91287092917527685576161630466800355658790782499663875;
  NormalCoefficients c;
  c.kn = 4. / 3. * y_eff * sqrtval;
  c.kt = st;
  c.gamman = -2. * kSqrtFiveSixths * beta * std::sqrt(sn * meff);
  c.gammat = tangential_damping ? -2. * kSqrtFiveSixths * beta * std::sqrt(st * meff) : 0.0;
  c.kn /= nktv2p;
  c.kt /= nktv2p;
  return c;
}

// hooke (normal_model_hooke.h, `viscous off`, `ktToKnUser off`): Y*, ln e of the
// type pair, characteristicVelocity v_c, sqrtval = sqrt(reff) (no overlap dependence):
//   kn = 16/15 sqrtval Y* (15 meff v_c^2 / (16 sqrtval Y*))^(1/5), kt = kn,
//   gamman = sqrt(4 meff kn ln^2 e / (ln^2 e + pi^2)), gammat = gamman (0 without
//   tangential damping).
inline NormalCoefficients hooke_coefficients(double y_eff, double log_e, double char_vel, bool tangential_damping,
                                             double nktv2p, double reff, double meff) {
  const double sqrtval = std::sqrt(reff);
  NormalCoefficients c;
  c.kn = 16. / 15. * sqrtval * y_eff * std::pow(15. * meff * char_vel * char_vel / (16. * sqrtval * y_eff), 0.2);
  c.kt = c.kn;
  const double log_e_sq = log_e * log_e;
  c.gamman = std::sqrt(4. * meff * c.kn * log_e_sq / (log_e_sq + M_PI * M_PI));
  c.gammat = tangential_damping ? c.gamman : 0.0;
  c.kn /= nktv2p;
  c.kt /= nktv2p;
  return c;
}

// hooke/stiffness (normal_model_hooke_stiffness.h, `absolute_damping off`):
// k_n, k_t [force/length], gamma_n, gamma_t [1/time]:
//   kn = k_n, kt = k_t, gamman = meff gamma_n, gammat = meff gamma_t (0 without
//   tangential damping).
inline NormalCoefficients hooke_stiffness_coefficients(double k_n, double k_t, double gamma_n, double gamma_t,
                                                       bool tangential_damping, double nktv2p, double meff) {
  NormalCoefficients c;
  c.kn = k_n;
  c.kt = k_t;
  c.gamman = meff * gamma_n;
  c.gammat = tangential_damping ? meff * gamma_t : 0.0;
  c.kn /= nktv2p;
  c.kt /= nktv2p;
  return c;
}

// hooke/hysteresis (normal_model_hooke_hysteresis.h, `viscous off`): kn, kt
// as hooke's, the damping in that header's own form,
//   gamman = sqrt(4 meff kn / (1 + (pi / ln e)^2)), gammat = gamman (0 without
//   tangential damping); e = 1 gives gamman = 0.
inline NormalCoefficients hooke_hysteresis_coefficients(double y_eff, double log_e, double char_vel,
                                                        bool tangential_damping, double nktv2p, double reff,
                                                        double meff) {
  const double sqrtval = std::sqrt(reff);
  NormalCoefficients c;
  c.kn = 16. / 15. * sqrtval * y_eff * std::pow(15. * meff * char_vel * char_vel / (16. * sqrtval * y_eff), 0.2);
  c.kt = c.kn;
  c.gamman = std::sqrt(4. * meff * c.kn / (1. + (M_PI / log_e) * (M_PI / log_e)));
  c.gammat = tangential_damping ? c.gamman : 0.0;
  c.kn /= nktv2p;
  c.kt /= nktv2p;
  return c;
}

// The hysteretic (Walton-Braun, with Luding's adhesion) force of
// hooke/hysteresis at overlap deltan with the contact's largest overlap so far
// delta_max (LIGGGHTS' history value "deltaMax"), from kn (hooke's) and the
// type pair's coefficientMaxElasticStiffness k2max_ratio (k2Max = ratio kn),
// coefficientAdhesionStiffness kc_ratio (kc = ratio kn) and
// coefficientPlasticityDepth phi_f:
//   delta_max <- max(delta_max, deltan);  deltaMaxLim = k2Max/(k2Max - kn) phi_f 2 reff
//   k2 = kn + (k2Max - kn) delta_max/deltaMaxLim (k2Max beyond deltaMaxLim)
//   loading (deltan = delta_max < deltaMaxLim): f = kn deltan
//   un-/reloading:                              f = k2 (deltan - delta_max) + kn delta_max
//                                               (beyond deltaMaxLim: k2Max (deltan - deltaMaxLim) + kn deltaMaxLim)
//   adhesive, where that would fall below -kc deltan: f = -kc deltan, and
//     delta_max moves to 0.5 (deltan + sqrt(deltan^2 + 4 (kn + kc) deltan deltaMaxLim / (k2Max - kn)))
// [force, length]. The stored energy is the un-/reloading line's, U = f^2 / (2
// k2) (that line is f = k2 (deltan - delta_0)); it is continuous across the
// branches. The plastic loss is the power the force puts into the contact
// less the rate of U: on the loading and adhesive branches Gamma_p =
// plastic_slope d(deltan)/dt (>= 0 when the branch is followed: loading
// deltan grows, adhesive it shrinks), with plastic_slope = f - dU/d(deltan)
// along the branch (delta_max moving with deltan); 0 on the un-/reloading line
// (elastic).
struct HysteresisForce {
  double f = 0.0;              // the hysteretic normal force along en [force]
  double k2 = 0.0;             // the un-/reloading stiffness [force/length]
  double energy = 0.0;         // U = f^2 / (2 k2) [energy]
  double plastic_slope = 0.0;  // Gamma_p / (d deltan / dt) on the plastic branches [force]
  double delta_max = 0.0;      // as LIGGGHTS leaves it in the history [length]
};
// Re-evaluated after LIGGGHTS' pass, the stored delta_max of an adhesive
// contact is already the moved one, which puts the un-/reloading line through
// (deltan, -kc deltan) up to rounding: a line within 1e-10 kn deltan of the
// adhesive force counts as adhesive (the force LIGGGHTS applied).
inline HysteresisForce hysteresis_force(double kn, double deltan, double delta_max_stored, double reff,
                                        double k2max_ratio, double kc_ratio, double phi_f) {
  HysteresisForce h;
  const double k2_max = kn * k2max_ratio, kc = kn * kc_ratio;
  const double delta_max = deltan > delta_max_stored ? deltan : delta_max_stored;
  h.delta_max = delta_max;
  const double delta_max_lim = (k2_max / (k2_max - kn)) * phi_f * 2 * reff;
  const double slope_k2 = (k2_max - kn) / delta_max_lim;  // dk2/d(delta_max) below deltaMaxLim
  const double adhesive_line = -kc * deltan + 1e-10 * kn * deltan;
  // the adhesive branch: delta_max(deltan), k2 there, and
  // U = kc^2 deltan^2 / (2 k2(delta_max(deltan)))
  auto adhesive = [&]() {
    h.f = -kc * deltan;
    const double c = 4 * (kn + kc) * delta_max_lim / (k2_max - kn);
    const double root = std::sqrt(deltan * deltan + c * deltan);
    h.delta_max = 0.5 * (deltan + root);
    const bool below = h.delta_max < delta_max_lim;
    h.k2 = below ? kn + slope_k2 * h.delta_max : k2_max;
    const double dk2 = below ? slope_k2 * 0.5 * (1 + (2 * deltan + c) / (2 * root)) : 0.0;
    const double du = kc * kc * deltan / h.k2 - kc * kc * deltan * deltan * dk2 / (2 * h.k2 * h.k2);
    h.plastic_slope = h.f - du;
  };
  if (delta_max >= delta_max_lim) {  // big overlap: the k2Max line
    h.k2 = k2_max;
    const double f_tmp = k2_max * (deltan - delta_max_lim) + kn * delta_max_lim;
    if (f_tmp >= adhesive_line)
      h.f = f_tmp;
    else
      adhesive();
  } else {
    h.k2 = kn + slope_k2 * delta_max;
    const double f_tmp = h.k2 * (deltan - delta_max) + kn * delta_max;
    if (f_tmp >= kn * deltan) {  // loading: U = kn^2 deltan^2 / (2 k2(deltan))
      h.f = kn * deltan;
      h.plastic_slope = h.f - (kn * kn * deltan / h.k2 - kn * kn * deltan * deltan * slope_k2 / (2 * h.k2 * h.k2));
    } else if (f_tmp >= adhesive_line) {
      h.f = f_tmp;
    } else {
      adhesive();
    }
  }
  h.energy = h.f * h.f / (2 * h.k2);
  return h;
}

// Elastic energy of the normal spring, the integral of Fn_el over the overlap:
// Hertz laws (Fn_el ~ deltan^1.5) U = 0.4 Fn_el deltan; Hooke laws (kn
// constant during a contact) U = 0.5 Fn_el deltan [energy].
inline double hertz_spring_energy(double fn_elastic, double deltan) { return 0.4 * fn_elastic * deltan; }
inline double hooke_spring_energy(double fn_elastic, double deltan) { return 0.5 * fn_elastic * deltan; }

}  // namespace friction
