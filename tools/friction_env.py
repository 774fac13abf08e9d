"""Where the tools and the tests find the programs and the input scripts, and
the environment they run mpirun in (one place for tools/sweep.py,
tests/liggghts/harness.py and the scripts that use them).

  FRICTION_EXE          liggghts-friction      (default: build/liggghts-friction)
  FRICTION_LAMMPS_EXE   lammps-friction        (default: build/lammps-friction)
  FRICTION_LAMMPS_CHECK lammps-friction-check  (default: build/lammps-friction-check, tests/lammps/)
  FRICTION_RESTITUTION  friction-restitution   (default: build/friction-restitution)
  FRICTION_INPUTS       the input scripts      (default: inputs/)

The defaults are in the repository this file is in (tests/CMakeLists.txt sets
them for CTest). ENV is this process's environment plus Open MPI's
permission to run as root (containers, CI) and to start more ranks than there
are cores.
"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

EXE = os.environ.get("FRICTION_EXE", os.path.join(ROOT, "build", "liggghts-friction"))
LAMMPS_EXE = os.environ.get("FRICTION_LAMMPS_EXE", os.path.join(ROOT, "build", "lammps-friction"))
LAMMPS_CHECK = os.environ.get("FRICTION_LAMMPS_CHECK", os.path.join(ROOT, "build", "lammps-friction-check"))
RESTITUTION = os.environ.get("FRICTION_RESTITUTION", os.path.join(ROOT, "build", "friction-restitution"))
INPUTS = os.environ.get("FRICTION_INPUTS", os.path.join(ROOT, "inputs"))

MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}
ENV = dict(os.environ, **MPI_ENV)
