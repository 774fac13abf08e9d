// LIGGGHTS 3.8 has no plugin loader: its style tables are the private members
// Modify::fix_map and Modify::compute_map, filled in the Modify constructor.
// C++ allows an explicit template instantiation to name a private member
// ([temp.explicit]/12), so the templates below hand out pointers-to-member for
// the two maps; registration then inserts our creators. (The other places that
// reach into LIGGGHTS internals are src/liggghts/: the contact models'
// settings, and the energy ledger's wrapper models registered below.)
#include "register_styles.h"

#include <map>
#include <memory>
#include <string>

#include "compute.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "compute_dissipation/compute_dissipation.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "fix_pressure_wall/fix_pressure_wall.h"
#include "liggghts/dissipation_seam_liggghts.h"
#include "liggghts/ledger_liggghts.h"

namespace {

using LAMMPS_NS::Compute;
using LAMMPS_NS::Fix;
using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::Modify;

// Same signatures as the private typedefs Modify::ComputeCreator / FixCreator.
using ComputeCreator = Compute* (*)(LAMMPS*, int, int, char**);
using FixCreator = Fix* (*)(LAMMPS*, int, char**);

struct ComputeMapTag {
  using type = std::map<std::string, ComputeCreator>* Modify::*;
  friend type member(ComputeMapTag);
};
struct FixMapTag {
  using type = std::map<std::string, FixCreator>* Modify::*;
  friend type member(FixMapTag);
};

template <typename Tag, typename Tag::type M>
struct Expose {
  friend typename Tag::type member(Tag) { return M; }
};
template struct Expose<ComputeMapTag, &Modify::compute_map>;
template struct Expose<FixMapTag, &Modify::fix_map>;

template <typename T>
Fix* make_fix(LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

// LIGGGHTS' compute creator passes iarg by value; the Compute constructor
// takes it by reference and advances it past the arguments it read. The
// compute talks to LIGGGHTS through its seam (engine_seam.h).
Compute* make_compute_dissipation(LAMMPS* lmp, int iarg, int narg, char** arg) {
  return new LAMMPS_NS::ComputeDissipation(std::make_unique<LAMMPS_NS::LiggghtsDissipationSeam>(lmp), lmp, iarg, narg,
                                           arg);
}

}  // namespace

namespace friction {

void register_styles(LAMMPS* lmp) {
  // the energy ledger's wrapper contact models, under the stock models' names
  // (src/liggghts/ledger_liggghts.h): before the input defines a pair style
  friction_liggghts::register_ledger_models();
  std::map<std::string, FixCreator>& fixes = *(lmp->modify->*member(FixMapTag{}));
  fixes["pressure/wall"] = &make_fix<LAMMPS_NS::FixPressureWall>;
  fixes["dissipation/sampler"] = &make_fix<LAMMPS_NS::FixDissipationSampler>;
  std::map<std::string, ComputeCreator>& computes = *(lmp->modify->*member(ComputeMapTag{}));
  // one class, three outputs chosen by the style name (compute_dissipation.h)
  computes["dissipation"] = &make_compute_dissipation;
  computes["dissipation/atom"] = &make_compute_dissipation;
  computes["dissipation/local"] = &make_compute_dissipation;
}

}  // namespace friction
