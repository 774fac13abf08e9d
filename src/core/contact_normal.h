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

enum class NormalLaw { kHertzStiffness, kHertz, kHooke, kHookeStiffness };

// "hertz/stiffness", "hertz", "hooke", "hooke/stiffness": LIGGGHTS' model names.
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

// Elastic energy of the normal spring, the integral of Fn_el over the overlap:
// Hertz laws (Fn_el ~ deltan^1.5) U = 0.4 Fn_el deltan; Hooke laws (kn
// constant during a contact) U = 0.5 Fn_el deltan [energy].
inline double hertz_spring_energy(double fn_elastic, double deltan) { return 0.4 * fn_elastic * deltan; }
inline double hooke_spring_energy(double fn_elastic, double deltan) { return 0.5 * fn_elastic * deltan; }

}  // namespace friction
