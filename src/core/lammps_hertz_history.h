// One sphere-sphere contact of LAMMPS' `pair_style gran/hertz/history`
// (GRANULAR package, LAMMPS 29 Sep 2021 update 2 as packaged by Debian 12),
// re-evaluated after the force pass, engine-independent: the LAMMPS law
// beside LIGGGHTS' family (contact_law.h). It takes the same ContactInput and
// returns the same ContactForcePass, so the rates (contact_power.h, with the
// lever arms of lammps_contact_forces below) and everything after them are
// shared.
//
// Reproduces PairGranHertzHistory::compute() of
// src/GRANULAR/pair_gran_hertz_history.cpp (sphere-sphere, no rigid bodies,
// no frozen atoms), in its order:
//
//   delta = x_i - x_j,  r = |delta|,  deltan = (rad_i + rad_j) - r > 0
//   vr = v_i - v_j,  vnnr = vr . delta,  vt = vr - delta vnnr / r^2
//   wr = (rad_i w_i + rad_j w_j) / r            (lever arm: the full radius)
//   vtr = vt - wr x delta                       (contact-point tangential velocity)
//   polyhertz = sqrt(deltan rad_i rad_j / (rad_i + rad_j)),  meff = m_i m_j / (m_i + m_j)
//   ccel = polyhertz (kn deltan / r - meff gamman vnnr / r^2); limit_damping: ccel >= 0
//   normal force on i: ccel delta, i.e. Fn = ccel r along en = delta / r
//   Ft = -polyhertz (kt shear + meff gammat vtr)          (spring + damping together)
//   if |Ft| > xmu |Fn|: Ft *= xmu |Fn| / |Ft| and the history is set so that
//   -polyhertz (kt shear + meff gammat vtr) is the capped force (the damping is
//   folded into the stored history), or Ft = 0 if the history was 0.
//
// Differences from LIGGGHTS' hertz/stiffness + history (contact_law.h,
// contact_tangential.h):
// Coulomb's cap tests the spring plus the tangential damping (LIGGGHTS: the
// spring alone, damping only when sticking); the lever arm of the spin is the
// full radius (LIGGGHTS: rad - deltan/2); one global set of coefficients
// (kt NULL = 2/7 kn, gammat NULL = gamman/2, dampflag 0 sets gammat = 0, all
// resolved by LAMMPS before they reach here).
//
// The history `shear` passed in is the one the pair stored after this step's
// increment, projection and rescaling. After a rescale |Ft| = xmu|Fn| to
// round-off; sliding is detected as |Ft| >= xmu |Fn| (1 - eps) (kSlidingEps,
// as for LIGGGHTS) and the cap is re-applied, which is idempotent after a
// rescale and reproduces LAMMPS when the history was not updated (setup).
// Velocities: those of the force pass (post_force: x(t+dt), v(t+dt/2)).
#pragma once

#include <cstddef>
#include <string>

#include "contact_law.h"
#include "contact_power.h"

namespace friction {

// The pair's coefficients as it stores them (PairGranHookeHistory's kn, kt,
// gamman, gammat, xmu): kn, kt are the pair_style values over force->nktv2p
// [force/area]; gamman, gammat [1/(time length)].
struct LammpsHertzHistoryParams {
  double kn = 0.0, kt = 0.0;
  double gamman = 0.0, gammat = 0.0;
  double xmu = 0.0;
  int dampflag = 1;            // 0: LAMMPS has set gammat to 0
  bool limit_damping = false;  // pair_style keyword limit_damping (not in the pair's restart settings)
  bool tangential_damping() const { return gammat > 0.0; }
};

// The bytes PairGranHookeHistory::write_restart_settings() writes: kn kt gamman
// gammat xmu (doubles), dampflag (int), in native layout. Throws ArgError
// (keyword "pair_style") if `size` is not that record's size.
LammpsHertzHistoryParams lammps_params_from_restart_settings(const void* bytes, std::size_t size);
constexpr std::size_t kLammpsRestartSettingsSize = 5 * sizeof(double) + sizeof(int);

// Leaves every field but in_contact uninitialised when there is no contact.
ContactForcePass lammps_hertz_history_force_pass(const ContactInput& in, const LammpsHertzHistoryParams& p,
                                               double sliding_eps = kSlidingEps);

// contact_forces() with LAMMPS' lever arms (the full radii rad_i, rad_j) for
// the full-step contact-point velocity of contact_rates(). The damping part of
// a sticking contact is -polyhertz meff gammat vtr, as there; a sliding
// contact's whole tangential force is friction.
ContactForces lammps_contact_forces(const ContactInput& in, const ContactForcePass& c);

// contact_rates(lammps_contact_forces(in, c), ...) at the force pass's own
// velocities; all 0 when the grains do not touch.
ContactRates lammps_rates_at_force_pass(const ContactInput& in, const ContactForcePass& c);

}  // namespace friction
