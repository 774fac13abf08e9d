// liggghts-friction and lammps-friction: the engine's stock driver (the same
// command line as `liggghts` or `lmp`: -in, -var, -log, -echo, -screen, ...)
// with this package's styles registered. Compiled once per engine: the
// engine's registration (src/register_styles.cpp for LIGGGHTS,
// src/lammps/register_styles_lammps.cpp for LAMMPS) provides register_styles.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "register_styles.h"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  friction::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
