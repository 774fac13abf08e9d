#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build, and run the main job
# (a short constant-pressure shear of 3000 grains on 2 MPI ranks) that prints
# its thermo columns and a summary. Extra arguments go to LIGGGHTS (-var ...).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p runs/demo
np=$(( $(nproc) < 2 ? 1 : 2 ))
cd runs/demo
mpirun -np "$np" ../../build/liggghts-friction -in ../../inputs/in.shear -var inputs ../../inputs "$@"
