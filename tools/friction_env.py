"""Where the tools and the tests find the programs and the input scripts, and
the environment they run mpirun in (one place for tools/sweep.py,
tests/liggghts/harness.py and the scripts that use them).

  FRICTION_EXE          liggghts-friction      (default: build/liggghts-friction)
  FRICTION_RESTITUTION  friction-restitution   (default: build/friction-restitution)
  FRICTION_INPUTS       the input scripts      (default: inputs/)

The defaults are in the repository this file is in (tests/CMakeLists.txt sets
all three for CTest). ENV is this process's environment plus Open MPI's
permission to run as root (containers, CI) and to start more ranks than there
are cores.
"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

EXE = os.environ.get("FRICTION_EXE", os.path.join(ROOT, "build", "liggghts-friction"))
RESTITUTION = os.environ.get("FRICTION_RESTITUTION", os.path.join(ROOT, "build", "friction-restitution"))
INPUTS = os.environ.get("FRICTION_INPUTS", os.path.join(ROOT, "inputs"))

MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}
ENV = dict(os.environ, **MPI_ENV)
