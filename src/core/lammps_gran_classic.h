// One contact of LAMMPS' classic granular pair styles `gran/hooke`,
// `gran/hooke/history` and `gran/hertz/history` (GRANULAR package, LAMMPS 29
// Sep 2021 update 2 as packaged by Debian 12), and of the same laws on `fix
// wall/gran` and `fix wall/gran/region` walls, re-evaluated after the force
// pass, engine-independent: the LAMMPS laws beside LIGGGHTS' family
// (contact_law.h). They take the same ContactInput / WallContactInput and
// return the same ContactForcePass, so the rates (contact_power.h, with the
// lever arms of lammps_contact_forces below) and everything after them are
// shared.
//
// Reproduces PairGranHookeHistory::compute() (pair_gran_hooke_history.cpp),
// PairGranHertzHistory::compute() (pair_gran_hertz_history.cpp),
// PairGranHooke::compute() (pair_gran_hooke.cpp) and FixWallGran::hooke(),
// hooke_history(), hertz_history() (fix_wall_gran.cpp), in their order:
//
//   delta = x_i - x_j (a wall: from the wall's contact point), r = |delta|,
//   deltan = (rad_i + rad_j) - r > 0 (a wall: rad_i - r >= 0)
//   vr = v_i - v_j (a wall: v_i - v_wall), vnnr = vr . delta, vt = vr - delta vnnr / r^2
//   wr = (rad_i w_i + rad_j w_j) / r     (lever arm: the full radius; a wall: rad_i w_i / r)
//   vtr = vt - wr x delta                (contact-point tangential velocity)
//   meff = m_i m_j / (m_i + m_j); a frozen grain (fix freeze): the other's mass; a wall: m_i
//   poly = 1 (hooke styles); sqrt(deltan rad_i rad_j / (rad_i + rad_j)) (hertz pair);
//          sqrt(deltan rad_i) (flat wall), sqrt(deltan rad_i rwall / (rwall + rad_i)) (curved)
//   ccel = poly (kn deltan / r - meff gamman vnnr / r^2); limit_damping: ccel >= 0
//   normal force on i: ccel delta, i.e. Fn = ccel r along en = delta / r
//   history styles: Ft = -poly (kt shear + meff gammat vtr)   (spring + damping together)
//     if |Ft| > xmu |Fn|: Ft *= xmu |Fn| / |Ft| and the history is set so that
//     -poly (kt shear + meff gammat vtr) is the capped force (the damping is
//     folded into the stored history), or Ft = 0 if the history was 0.
//   gran/hooke (no history): Ft = -min(xmu |Fn|, meff gammat |vtr|) vtr / |vtr|
//
// Differences from LIGGGHTS' laws (contact_law.h, contact_tangential.h):
// Coulomb's cap tests the spring plus the tangential damping (LIGGGHTS: the
// spring alone, damping only when sticking); the lever arm of the spin is the
// full radius (LIGGGHTS: rad - deltan/2); one global set of coefficients per
// pair style or wall (kt NULL = 2/7 kn, gammat NULL = gamman/2, dampflag 0
// sets gammat = 0, all resolved by LAMMPS before they reach here).
//
// The history `shear` passed in is the one the pair (or wall) stored after
// this step's increment, projection and rescaling. After a rescale |Ft| =
// xmu|Fn| to round-off; sliding is detected as |Ft| >= xmu |Fn| (1 - eps)
// (kSlidingEps, as for LIGGGHTS) and the cap is re-applied, which is
// idempotent after a rescale and reproduces LAMMPS when the history was not
// updated (setup). gran/hooke has no history: it slides when the damping
// exceeds the cap (a sticking contact's whole force is tangential damping).
// Velocities: those of the force pass (post_force: x(t+dt), v(t+dt/2)).
#pragma once

#include <cstddef>
#include <string>

#include "contact_law.h"
#include "contact_power.h"

namespace friction {

// Which law: the pair style (gran/hooke, gran/hooke/history,
// gran/hertz/history) or the `fix wall/gran` style (hooke, hooke/history,
// hertz/history).
enum class LammpsGranStyle { kHooke, kHookeHistory, kHertzHistory };
// "gran/hooke", "gran/hooke/history", "gran/hertz/history"
const char* lammps_gran_pair_style_name(LammpsGranStyle style);
// The style of a pair style name; false (and *style unchanged) for any other.
bool lammps_gran_style_from_pair_style(const char* name, LammpsGranStyle* style);

// The coefficients as the pair style or wall stores them
// (PairGranHookeHistory's, FixWallGran's kn, kt, gamman, gammat, xmu): kn, kt
// [force/length]; for Hertz (pair and wall) over force->nktv2p, as LAMMPS
// divides them [force/area]; gamman, gammat [1/time; Hertz 1/(time length)].
struct LammpsGranParams {
  LammpsGranStyle style = LammpsGranStyle::kHertzHistory;
  double kn = 0.0, kt = 0.0;
  double gamman = 0.0, gammat = 0.0;
  double xmu = 0.0;
  int dampflag = 1;            // 0: LAMMPS has set gammat to 0
  bool limit_damping = false;  // keyword limit_damping of the pair style or wall
  bool tangential_damping() const { return gammat > 0.0; }
  bool history() const { return style != LammpsGranStyle::kHooke; }
  bool hertz() const { return style == LammpsGranStyle::kHertzHistory; }
};

// Grains held by fix freeze: meff is the other grain's mass (LAMMPS' rule).
struct LammpsFrozen {
  bool i = false, j = false;
};
// The effective mass of a pair contact, as LAMMPS' granular pair styles take it.
inline double lammps_meff(const ContactInput& in, LammpsFrozen frozen) {
  double meff = in.mi * in.mj / (in.mi + in.mj);
  if (frozen.i) meff = in.mj;
  if (frozen.j) meff = in.mi;
  return meff;
}

// A pair contact. Leaves every field but in_contact uninitialised when there
// is no contact.
ContactForcePass lammps_gran_force_pass(const ContactInput& in, const LammpsGranParams& p, LammpsFrozen frozen = {},
                                        double sliding_eps = kSlidingEps);

// A wall contact (FixWallGran's hooke, hooke_history, hertz_history):
// in.delta from the wall's contact point to the centre, in.overlap = radi -
// |delta|; a contact when |delta| <= radi (touching counts, as there). rwall:
// LAMMPS' wall curvature radius (0 flat; zcylinder -2 or +2 cylinder radii;
// region walls the contact's `radius`), used by hertz/history only.
ContactForcePass lammps_wall_force_pass(const WallContactInput& in, const LammpsGranParams& p, double rwall,
                                        double sliding_eps = kSlidingEps);

// contact_forces() with LAMMPS' lever arms (the full radii rad_i, rad_j; a
// wall: rad_i and 0) for the full-step contact-point velocity of
// contact_rates(). The damping part of a sticking contact is -poly meff
// gammat vtr, as there; a sliding contact's whole tangential force is
// friction.
ContactForces lammps_contact_forces(const ContactInput& in, const ContactForcePass& c);
ContactForces lammps_wall_contact_forces(const WallContactInput& in, const ContactForcePass& c);

// contact_rates(lammps_contact_forces(in, c), ...) at the force pass's own
// velocities; all 0 when the grains do not touch.
ContactRates lammps_rates_at_force_pass(const ContactInput& in, const ContactForcePass& c);

}  // namespace friction
