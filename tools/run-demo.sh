#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build, and run the main job
# (a short constant-pressure shear of 3000 grains on 2 MPI ranks) that prints
# its thermo columns and a summary. Extra arguments go to the engine (-var ...).
# With --lammps first, the same job on LAMMPS (build/lammps-friction,
# inputs/lammps/in.shear, output in runs/demo-lammps/).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=liggghts-friction scene=in.shear out=runs/demo
if [ "${1:-}" = "--lammps" ]; then
  shift
  exe=lammps-friction scene=lammps/in.shear out=runs/demo-lammps
fi
bash tools/install-deps.sh
bash tools/build.sh
[ -x "build/$exe" ] || { echo "run-demo.sh: build/$exe was not built (see CMake's messages)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
np=$(( $(nproc) < 2 ? 1 : 2 ))
cd "$out"
mpirun -np "$np" "../../build/$exe" -in "../../inputs/$scene" -var inputs ../../inputs "$@"
