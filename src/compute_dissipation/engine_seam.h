// The seam between compute dissipation and an engine: everything the shared
// adapter (src/compute_dissipation/) cannot do through the API LIGGGHTS 3.8
// and LAMMPS have in common, as one interface. Each engine implements it once:
//
//   LIGGGHTS 3.8  src/liggghts/dissipation_seam_liggghts.cpp  LiggghtsDissipationSeam
//   LAMMPS        src/lammps/dissipation_seam_lammps.cpp      LammpsDissipationSeam
//
// and its registration file (src/register_styles.cpp,
// src/lammps/register_styles_lammps.cpp) creates the compute with it: the
// engine a compute talks to is chosen there, by name, not by the linker.
// The only other per-engine code of the styles is the sampler fix's ghost
// communication, whose virtuals the engines name differently (pack_comm /
// pack_forward_comm): each seam file defines that engine's pair.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/dissipation_args.h"
#include "core/dissipation_sample.h"
#include "core/restitution.h"

namespace LAMMPS_NS {

class Fix;
class ContactRecorder;

// Where a contact's history values sit in its per-contact history (-1: the
// law keeps none): the tangential model's shear (3), the rolling model's
// stored torque (3), the normal model's largest overlap (1, hooke/hysteresis).
struct HistoryLayout {
  int shear = -1, roll = -1, normal = -1;
  int twist = -1;  // LAMMPS pair_style granular's twist angle
  bool any() const { return shear >= 0 || roll >= 0 || normal >= 0 || twist >= 0; }
};

class DissipationSeam {
 public:
  virtual ~DissipationSeam() = default;
  virtual const char* engine_name() const = 0;  // "LIGGGHTS", "LAMMPS": for messages

  // What init() needs of the contact law, read from the pair style.
  struct Law {
    // for the time-step advice: the normal law and its stiffest type pair
    // (k_n or Y* over nktv2p, char_vel; no grains yet)
    friction::CollisionSetup stiffest_pair;
    std::string name;              // e.g. "model hertz/stiffness", for messages
    double elastic_factor = 0.4;   // U = factor F_el deltan (friction::elastic_energy_factor)
  };
  // How the seam stops a run or warns: the compute's ERROR / WARNING lines.
  struct Messages {
    std::function<void(const std::string&)> fail;  // does not return
    std::function<void(const std::string&)> warn;
  };

  // init(): checks the pair style (ERROR naming what is not supported) and
  // reads its law per type pair; then finds the fix wall/gran walls whose
  // contacts count (a WARNING, once, naming each one that cannot).
  virtual Law init_contact_law(const friction::DissipationArgs& args, const Messages& m) = 0;
  virtual void find_gran_walls(const friction::DissipationArgs& args, const Messages& m) = 0;

  // keyword ledger (the every-step energy ledger, LIGGGHTS only): at init,
  // "" if the pair style's contact model books it (the package's wrapper
  // models), else what stops it (named in the compute's ERROR); the walls
  // the ledger does not cover are named in a WARNING by the seam. Then
  // ledger_enable() switches the booking on or off, and ledger_take() hands
  // over the sums of the passes since the last call and zeroes them
  // (friction_liggghts::LedgerStep order, kLedgerStepValues values).
  virtual std::string ledger_problem(const Messages& /*m*/) { return std::string(engine_name()) + " has no energy ledger"; }
  virtual void ledger_enable(bool /*on*/) {}
  virtual void ledger_take(double* /*sums*/) {}

  // post_force of a sample step: every contact of the pair style with a grain
  // of the group, once over all ranks, re-evaluated with the engine's law and
  // handed to the recorder (the shared loop of contact_loop.h).
  virtual void contact_pass(ContactRecorder& recorder) = 0;
  // The counted fix wall/gran walls: any (then the two calls below are made),
  // the velocities their force pass saw (post_force), and this rank's
  // contacts of the group with them (end of step).
  virtual bool has_gran_walls() const = 0;
  virtual void save_half_step() = 0;
  virtual void gather_gran_walls(int groupbit, friction::GranWallSums& out) const = 0;

  // keyword check_forces: the force and torque of one fix wall/gran wall on
  // each local grain of the group, added to per_atom[6 i .. 6 i + 2] and
  // [6 i + 3 .. 6 i + 5] (the contacts gather_gran_walls counts,
  // re-evaluated); false if the wall is not counted.
  virtual bool gran_wall_forces(const Fix* wall, int groupbit, double* per_atom) const = 0;

  // The acceleration of a fix gravity [length/time^2]; false if it cannot tell.
  virtual bool gravity_of(Fix* gravity, double g[3]) const = 0;

  // Events between samples (LAMMPS granular's jkr pull-offs): when
  // tracks_events(), the sampler calls before_force() in pre_force and
  // after_force() in post_force at every step; after_force returns the
  // energy this rank's contacts of the group lost in the step [energy].
  virtual bool tracks_events() const { return false; }
  virtual void before_force() {}
  virtual double after_force(int /*groupbit*/) { return 0.0; }
  // ... and the walls', after every wall's post_force: in end_of_step, before
  // the sample is finished: the energy lost by LAMMPS fix wall/gran jkr
  // breaks, and the contacts that formed inside a region wall (count, their
  // stored energy) [energy]
  struct WallEvents {
    double lost = 0.0, entries = 0.0, entry_energy = 0.0;
  };
  virtual WallEvents walls_after_step(int /*groupbit*/) { return {}; }
};

}  // namespace LAMMPS_NS
