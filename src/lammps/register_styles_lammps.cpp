// Adds this package's styles to a LAMMPS instance, two ways, from one list:
//  - friction::register_styles(lmp) (src/register_styles.h): for Debian's
//    LAMMPS 20210929, which has no `plugin load`; its style tables
//    Modify::fix_map and Modify::compute_map are public, one entry per style;
//  - lammpsplugin_init (with FRICTION_LAMMPS_PLUGIN, when CMake found
//    lammpsplugin.h): the entry point of LAMMPS' PLUGIN package, so that a
//    LAMMPS built with it can `plugin load build/libfriction_lammps_styles.so`.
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

#ifdef FRICTION_LAMMPS_PLUGIN
#include "lammpsplugin.h"
#endif

namespace {

template <typename T>
LAMMPS_NS::Fix* make_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

// The compute talks to LAMMPS through its seam (engine_seam.h).
LAMMPS_NS::Compute* make_compute_dissipation(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::ComputeDissipation(std::make_unique<LAMMPS_NS::LammpsDissipationSeam>(lmp), lmp, narg, arg);
}

// The styles: the one list both ways of registering read.
struct FixStyle {
  const char* name;
  LAMMPS_NS::Fix* (*create)(LAMMPS_NS::LAMMPS*, int, char**);
  const char* info;
};
const FixStyle kFixes[] = {
    {"pressure/wall", &make_fix<LAMMPS_NS::FixPressureWall>, "rough walls of grains at constant pressure"},
    {"dissipation/sampler", &make_fix<LAMMPS_NS::FixDissipationSampler>, "internal to compute dissipation"},
};
struct ComputeStyle {
  const char* name;
  LAMMPS_NS::Compute* (*create)(LAMMPS_NS::LAMMPS*, int, char**);
  const char* info;
};
const ComputeStyle kComputes[] = {
    {"dissipation", &make_compute_dissipation, "dissipation rates and the friction decomposition (Hurley & Andrade 2015)"},
    // the same class, its output chosen by the style name (compute_dissipation.h)
    {"dissipation/atom", &make_compute_dissipation, "each grain's dissipation rates by mechanism at a sample step"},
    {"dissipation/local", &make_compute_dissipation, "each contact's dissipation rates by mechanism at a sample step"},
};

}  // namespace

namespace friction {

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  for (const FixStyle& f : kFixes) (*lmp->modify->fix_map)[f.name] = f.create;
  for (const ComputeStyle& c : kComputes) (*lmp->modify->compute_map)[c.name] = c.create;
}

}  // namespace friction

#ifdef FRICTION_LAMMPS_PLUGIN
namespace {
// Each style of a table through LAMMPS' register function.
template <class Style, std::size_t N>
void register_all(const Style (&table)[N], const char* style, lammpsplugin_t& plugin, lammpsplugin_regfunc reg,
                  void* lmp) {
  for (const Style& s : table) {
    plugin.style = style;
    plugin.name = s.name;
    plugin.info = s.info;
    plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2*>(s.create);
    reg(&plugin, lmp);
  }
}
}  // namespace

extern "C" void lammpsplugin_init(void* lmp, void* handle, void* regfunc) {
  lammpsplugin_t plugin;
  plugin.version = FRICTION_LAMMPS_PLUGIN;  // the LAMMPS_VERSION this library was built against
  plugin.author = "liggghts-friction";
  plugin.handle = handle;
  const auto reg = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  register_all(kFixes, "fix", plugin, reg, lmp);
  register_all(kComputes, "compute", plugin, reg, lmp);
}
#endif
