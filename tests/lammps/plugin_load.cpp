// A test of the `plugin load` route on Debian's LAMMPS, which is built
// without the PLUGIN package: this program links liblammps only (not our
// styles), opens the styles library with dlopen, calls its lammpsplugin_init
// with a register function that does what LAMMPS' plugin_register
// (src/PLUGIN/plugin.cpp, 29Sep2021) does for fix and compute styles (checks
// the version, puts the creator into Modify::fix_map / compute_map), then
// runs the input script. Every registered style is printed.
//
//   lammps-plugin-load LIBRARY.so [lmp arguments: -in FILE -var ...]
#include <dlfcn.h>
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "input.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {
int registered = 0;

void plugin_register(lammpsplugin_t* plugin, void* ptr) {
  auto* lmp = static_cast<LAMMPS*>(ptr);
  if (!plugin->version || std::strcmp(plugin->version, lmp->version) != 0) {
    std::fprintf(stderr, "plugin %s: built for LAMMPS %s, loaded into %s\n", plugin->name,
                 plugin->version ? plugin->version : "(none)", lmp->version);
    std::exit(3);
  }
  const std::string style = plugin->style;
  if (style == "compute") {
    (*lmp->modify->compute_map)[plugin->name] = reinterpret_cast<Modify::ComputeCreator>(plugin->creator.v2);
  } else if (style == "fix") {
    (*lmp->modify->fix_map)[plugin->name] = reinterpret_cast<Modify::FixCreator>(plugin->creator.v2);
  } else {
    std::fprintf(stderr, "plugin %s: unexpected style %s\n", plugin->name, plugin->style);
    std::exit(3);
  }
  ++registered;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("registered %s %s (%s)\n", plugin->style, plugin->name, plugin->info);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s LIBRARY.so [lmp arguments]\n", argv[0]);
    return 2;
  }
  MPI_Init(&argc, &argv);
  void* dso = dlopen(argv[1], RTLD_NOW | RTLD_GLOBAL);
  if (!dso) {
    std::fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror());
    return 3;
  }
  auto init = reinterpret_cast<lammpsplugin_initfunc>(dlsym(dso, "lammpsplugin_init"));
  if (!init) {
    std::fprintf(stderr, "%s has no lammpsplugin_init\n", argv[1]);
    return 3;
  }
  argv[1] = argv[0];
  LAMMPS* lmp = new LAMMPS(argc - 1, argv + 1, MPI_COMM_WORLD);
  init(lmp, dso, reinterpret_cast<void*>(&plugin_register));
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("registered styles: %d\n", registered);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
