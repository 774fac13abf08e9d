// Registers this package's styles in a LAMMPS instance (Debian's LAMMPS
// 20210929 has no `plugin load`). Its style tables Modify::fix_map and
// Modify::compute_map are public: one line per style. Declared in
// src/register_styles.h, like the LIGGGHTS registration (src/register_styles.cpp).
#include <memory>

#include "compute.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "compute_dissipation/compute_dissipation.h"
#include "compute_dissipation/fix_dissipation_sampler.h"
#include "fix_pressure_wall/fix_pressure_wall.h"
#include "lammps/dissipation_seam_lammps.h"
#include "register_styles.h"

namespace {

template <typename T>
LAMMPS_NS::Fix* make_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

// The compute talks to LAMMPS through its seam (engine_seam.h).
LAMMPS_NS::Compute* make_compute_dissipation(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::ComputeDissipation(std::make_unique<LAMMPS_NS::LammpsDissipationSeam>(lmp), lmp, narg, arg);
}

}  // namespace

namespace friction {

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  (*lmp->modify->fix_map)["pressure/wall"] = &make_fix<LAMMPS_NS::FixPressureWall>;
  (*lmp->modify->fix_map)["dissipation/sampler"] = &make_fix<LAMMPS_NS::FixDissipationSampler>;
  (*lmp->modify->compute_map)["dissipation"] = &make_compute_dissipation;
}

}  // namespace friction
