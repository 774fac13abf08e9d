// Registers this package's styles in a LAMMPS instance (Debian's LAMMPS
// 20210929 has no `plugin load`). Its style tables Modify::fix_map and
// Modify::compute_map are public: one line per style. Declared in
// src/register_styles.h, like the LIGGGHTS registration (src/register_styles.cpp).
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "fix_pressure_wall/fix_pressure_wall.h"
#include "register_styles.h"

namespace {

template <typename T>
LAMMPS_NS::Fix* make_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

}  // namespace

namespace friction {

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  (*lmp->modify->fix_map)["pressure/wall"] = &make_fix<LAMMPS_NS::FixPressureWall>;
}

}  // namespace friction
