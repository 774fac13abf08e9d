// liggghts-friction: the stock LIGGGHTS driver (same command line: -in, -var,
// -log, -echo, -screen, ...) with this package's styles registered.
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
