// The rolling-resistance models of LIGGGHTS 3.8's `pair_style gran ...
// rolling_friction R` (and `fix wall/gran ... rolling_friction R`),
// re-evaluated after the force pass: the rolling torque of one contact, from
// the normal model's Fn, kn deltan and kt, and the contact's stored history.
// Stateless, engine-independent (no LIGGGHTS headers).
//
// Sign convention (LIGGGHTS' r_torque, rolling_model_*.h): the model computes
// a vector t; grain i receives the torque -t and grain j +t (a wall: none).
// The torque's power on the grains is therefore -t . (w_i - w_j), and
//   P_r = t . (w_i - w_j)      [energy/time]
// is the rate at which the rolling resistance takes energy from them
// (contact_power.h splits it into dissipation and spring work).
//
// The relative spin the models see (their `wr`):
//   two grains   w_i - w_j;
//   a wall       cr w_i / r, cr = rad_i - overlap/2, r = rad_i - overlap
//                (surface_model_default.h's wall branch: the spin lever over
//                the distance, not the spin itself; the torque still acts on
//                w_i, so P_r = t . w_i).
// reff: rad_i rad_j / (rad_i + rad_j) for two grains, rad_i for a wall.
#pragma once

#include <cmath>

namespace friction {

// "off", "cdt", "epsd", "epsd2", "epsd3": LIGGGHTS' model names
// (rolling_model_*.h). luding is not modelled (the adapters refuse it by name).
enum class RollingLaw { kOff, kCdt, kEpsd2, kEpsd, kEpsd3 };
const char* rolling_law_name(RollingLaw law);
bool rolling_law_from_name(const char* name, RollingLaw* law);
// Values the model keeps per contact in the contact history: the epsd
// models' stored spring torque r_torque_old (3), after the tangential model's.
inline int rolling_history_values(RollingLaw law) {
  return law == RollingLaw::kEpsd2 || law == RollingLaw::kEpsd || law == RollingLaw::kEpsd3 ? 3 : 0;
}

struct RollingTorque {
  double t[3] = {0, 0, 0};  // LIGGGHTS' r_torque: -t on i, +t on j [force length]
  double kr = 0.0;          // the epsd models' rolling stiffness [force length]; 0 for cdt
  // epsd, epsd3: the dashpot's part of t (below the limit; 0 at it and for the
  // other models): its power t_damp . (w_i - w_j) is dissipated, the rest of
  // t is the spring's
  double t_damp[3] = {0, 0, 0};
  // The torque is at its limit mu_r |Fn| reff: the rolling friction slips and
  // all of P_r is dissipated. cdt: whenever it acts (a constant torque against
  // the relative spin); epsd2: when the spring was capped.
  bool at_limit = false;
};

// cdt (rolling_model_cdt.h): t = mu_r (kn deltan) reff wr / |wr| (0 if wr = 0),
// its component along en removed unless torsionTorque is on. fn_elastic is
// the normal model's kn deltan (the elastic normal force, not Fn).
inline RollingTorque cdt_rolling_torque(const double wr[3], const double en[3], double reff, double fn_elastic,
                                        double mu_r, bool torsion_torque) {
  RollingTorque out;
  const double wr_mag = std::sqrt(wr[0] * wr[0] + wr[1] * wr[1] + wr[2] * wr[2]);
  if (!(wr_mag > 0.0)) return out;
  const double scale = mu_r * fn_elastic * reff / wr_mag;
  for (int k = 0; k < 3; ++k) out.t[k] = wr[k] * scale;
  if (!torsion_torque) {
    const double tn = out.t[0] * en[0] + out.t[1] * en[1] + out.t[2] * en[2];
    for (int k = 0; k < 3; ++k) out.t[k] -= en[k] * tn;
  }
  out.at_limit = true;
  return out;
}

// epsd2 (rolling_model_epsd2.h), an elastic-plastic spring torque without a
// dashpot: LIGGGHTS adds kr wr dt to the stored torque (wr without its part
// along en unless torsionTorque is on), caps |t| at mu_r |Fn| reff and stores
// the result, which is the torque it applies. After the force pass the stored
// torque `history` is therefore the torque; the cap is re-applied (idempotent
// after a rescale) and the limit is detected as |t| >= mu_r |Fn| reff (1 - eps),
// as tangential history's sliding (contact_tangential.h, kSlidingEps).
// fn: the normal model's Fn (sidata.Fn, damping included); kt: its kt.
// The stored spring torque `history` into out.t, capped at mu_r |fn| reff,
// and whether it is at the cap (the epsd models').
inline void capped_spring_torque(const double history[3], double reff, double fn, double mu_r, double limit_eps,
                                 RollingTorque& out) {
  for (int k = 0; k < 3; ++k) out.t[k] = history[k];
  const double t_mag = std::sqrt(history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
  const double t_max = std::fabs(fn) * reff * mu_r;
  out.at_limit = t_mag > 0.0 && t_mag >= t_max * (1.0 - limit_eps);
  if (t_mag > t_max) {
    const double factor = t_max / t_mag;
    for (int k = 0; k < 3; ++k) out.t[k] *= factor;
  }
}
inline RollingTorque epsd2_rolling_torque(const double history[3], double reff, double fn, double kt, double mu_r,
                                          double limit_eps) {
  RollingTorque out;
  out.kr = kt * reff * reff;
  capped_spring_torque(history, reff, fn, mu_r, limit_eps, out);
  return out;
}

// epsd and epsd3 (rolling_model_epsd.h, rolling_model_epsd3.h): epsd2's
// spring with kr = kr_factor kn mu_r^2 reff^2 (epsd: kr_factor 2.25; epsd3:
// the scalar rollingStiffness), and, below the cap, a dashpot
//   t_damp = visc 2 sqrt(r_inertia kr) wr_tot
// (visc: coefficientRollingViscousDamping; wr_tot: wr without its part along
// en unless torsionTorque is on; r_inertia: 1.4 m_i r_i^2 m_j r_j^2 / (m_i r_i^2
// + m_j r_j^2) for two grains, 1.4 m_i r_i^2 at a wall, 1.5 in 2D). After the
// force pass the stored torque `history` is the spring's; the torque applied
// is history + t_damp (history alone at the cap, which is detected as for
// epsd2). kn: the normal model's; fn: its Fn (with the cohesion's under
// tangential_reduce).
inline RollingTorque epsd_rolling_torque(const double history[3], const double wr[3], const double en[3], double reff,
                                         double fn, double kn, double mu_r, double kr_factor, double visc,
                                         double r_inertia, bool torsion_torque, double limit_eps) {
  RollingTorque out;
  out.kr = kr_factor * kn * mu_r * mu_r * reff * reff;
  capped_spring_torque(history, reff, fn, mu_r, limit_eps, out);
  if (out.at_limit) return out;  // no dashpot at full mobilisation
  double wr_tot[3] = {wr[0], wr[1], wr[2]};
  if (!torsion_torque) {
    const double wn = wr[0] * en[0] + wr[1] * en[1] + wr[2] * en[2];
    for (int k = 0; k < 3; ++k) wr_tot[k] = wr[k] - en[k] * wn;
  }
  const double r_coef = visc * 2 * std::sqrt(r_inertia * out.kr);
  for (int k = 0; k < 3; ++k) {
    out.t_damp[k] = r_coef * wr_tot[k];
    out.t[k] += out.t_damp[k];
  }
  return out;
}

// The stored energy of the epsd models' spring, |t|^2 / (2 kr) [energy] (0 without a
// spring). Like the tangential spring's, it is not a potential (kr follows kt,
// which changes with the overlap): the energy balance counts the spring's
// work P_r instead (contact_power.h), and this is reported for information.
inline double rolling_spring_energy(const RollingTorque& r) {
  if (!(r.kr > 0.0)) return 0.0;
  const double s[3] = {r.t[0] - r.t_damp[0], r.t[1] - r.t_damp[1], r.t[2] - r.t_damp[2]};  // the spring's part
  return (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) / (2.0 * r.kr);
}

}  // namespace friction
