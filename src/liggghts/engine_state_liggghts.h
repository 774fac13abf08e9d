// compute dissipation on LIGGGHTS 3.8: the engine's state (the pair style, its
// law per type pair, the fix wall/gran walls whose contacts count), shared by
// compute_dissipation_liggghts.cpp (the pair style, the law, finding walls) and
// dissipation_wall_pass_liggghts.cpp (the walls' contacts in a sample).
#pragma once

#include <string>
#include <vector>

#include "compute_dissipation/compute_dissipation.h"
#include "core/contact_law.h"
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
  int history_offset;                  // of the shear in the contact's history; -1: no_history
  FixPropertyAtom* primitive_history;  // primitive wall with history: its per-atom history
  std::vector<GranMesh> meshes;        // mesh wall: its meshes; primitive: none
};

struct ComputeDissipation::EngineState {
  PairGran* pair = nullptr;
  friction::ContactLaw law;          // the pair style's models (init_contact_law), coefficients unset
  bool shear_history = true;         // tangential history: read the stored shear
  friction::ContactKernel kernel = nullptr;  // the force pass of law's models, chosen once per run
  int ntypes = 0;
  std::vector<friction::ContactLaw> params;  // per type pair, (i-1)*ntypes + (j-1)
  std::vector<GranWall> gran_walls;          // the counted fix wall/gran walls (find_gran_walls)
  std::vector<double> half_step;             // v, omega of the local grains in the force pass, 6 per grain
};

// "" if the protected state of a primitive wall the wall pass reads (its
// `shear` motion) is laid out as in the headers; else why not.
std::string primitive_wall_state_problem(FixWallGran* wall);

// This rank's contacts of the group (groupbit) with one wall into out, in the
// state of the walls' force pass (positions, the saved half-step velocities
// half_step) with rates from the full-step velocities.
void gather_gran_wall(const Atom* atom, int groupbit, int ntypes, const GranWall& w,
                      const std::vector<double>& half_step, friction::GranWallSums& out);

}  // namespace LAMMPS_NS
