// compute dissipation on LIGGGHTS 3.8: its seam (engine_seam.h), with the
// engine's state (the pair style, its law per type pair, the fix wall/gran
// walls whose contacts count), shared by dissipation_seam_liggghts.cpp (the
// pair style, the law, finding walls, the contact pass) and
// dissipation_wall_pass_liggghts.cpp (the walls' contacts in a sample).
#pragma once

#include <string>
#include <vector>

#include "pointers.h"

#include "compute_dissipation/engine_seam.h"
#include "core/contact_law.h"
#include "core/contact_power.h"
#include "core/dissipation_sample.h"

namespace LAMMPS_NS {

class Atom;
class FixMeshSurface;
class FixPropertyAtom;
class FixWallGran;
class PairGran;

// A mesh of a counted mesh wall.
struct GranMesh {
  FixMeshSurface* mesh;
  int wall_type;  // its atom type (LIGGGHTS' atomTypeWall): the type pair's coefficients
};

// A fix wall/gran wall whose contacts are counted, with its own law.
struct GranWall {
  FixWallGran* fix;
  friction::WallContactKernel kernel;
  std::vector<friction::ContactLaw> params;  // per type pair, (i-1)*ntypes + (j-1)
  double elastic_factor;
  HistoryLayout history;               // where the contact's history holds the shear, epsd2's torque, deltaMax
  FixPropertyAtom* primitive_history;  // primitive wall with history: its per-atom history
  std::vector<GranMesh> meshes;        // mesh wall: its meshes; primitive: none
};

// The seam of LIGGGHTS 3.8: `pair_style gran model M tangential T
// [cohesion C] [rolling_friction R]` (M: hertz/stiffness, hertz, hooke,
// hooke/stiffness, hooke/hysteresis; T: history, no_history; C: sjkr, sjkr2;
// R: cdt, epsd2),
// per type pair from fix property/global (src/core/contact_law.h); newton off
// (LIGGGHTS refuses newton on for it); primitive and mesh fix wall/gran walls.
class LiggghtsDissipationSeam : public DissipationSeam, protected Pointers {
 public:
  explicit LiggghtsDissipationSeam(class LAMMPS* lmp) : Pointers(lmp) {}
  const char* engine_name() const override { return "LIGGGHTS"; }
  Law init_contact_law(const friction::DissipationArgs& args, const Messages& m) override;
  void find_gran_walls(const friction::DissipationArgs& args, const Messages& m) override;
  void contact_pass(ContactRecorder& recorder) override;
  bool has_gran_walls() const override { return !gran_walls_.empty(); }
  void save_half_step() override;
  void gather_gran_walls(int groupbit, friction::GranWallSums& out) const override;
  bool gran_wall_forces(const Fix* wall, int groupbit, double* per_atom) const override;
  bool gravity_of(Fix* gravity, double g[3]) const override;
  std::string ledger_problem(const Messages& m) override;
  void ledger_enable(bool on) override;
  void ledger_take(double* sums) override;

 private:
  PairGran* pair_ = nullptr;
  friction::ContactLaw law_;          // the pair style's models, coefficients unset
  HistoryLayout history_;             // where the pair's contact history holds what the law keeps
  friction::ContactKernel kernel_ = nullptr;  // the force pass of law_'s models, chosen once per run
  int ntypes_ = 0;
  std::vector<friction::ContactLaw> params_;  // per type pair, (i-1)*ntypes + (j-1)
  std::vector<GranWall> gran_walls_;          // the counted fix wall/gran walls (find_gran_walls)
  std::vector<double> half_step_;             // v, omega of the local grains in the force pass, 6 per grain
  std::vector<std::string> warned_walls_;     // walls named in a WARNING already
};

// "" if the protected state of a primitive wall the wall pass reads (its
// `shear` motion) is laid out as in the headers; else why not.
std::string primitive_wall_state_problem(FixWallGran* wall);

// This rank's contacts of the group (groupbit) with one wall into out, in the
// state of the walls' force pass (positions, the saved half-step velocities
// half_step) with rates from the full-step velocities.
// per_atom (optional): each contact's force and torque on the grain also added to
// per_atom[6 i .. 6 i + 5] (keyword check_forces).
void gather_gran_wall(const Atom* atom, int groupbit, int ntypes, const GranWall& w,
                      const std::vector<double>& half_step, friction::GranWallSums& out, double* per_atom = nullptr);

}  // namespace LAMMPS_NS
