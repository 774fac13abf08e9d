"""The Slurm array job of a sweep: one array task per point, each the same
`tools/friction sweep run` with --points $SLURM_ARRAY_TASK_ID; the tasks
share the packing through the work directory's lock."""
import os

from ..engine import ROOT
from .lock import DEFAULT_TIMEOUT


def script(dataset, preset, npoints, np_, work, csv_path, time_limit, lock_timeout=DEFAULT_TIMEOUT,
           engine="liggghts"):
    """The sbatch script's text (work and csv_path absolute)."""
    return f"""#!/bin/bash
# Slurm array job: {dataset} at preset {preset}, one array task per point
# (the same runs as `tools/friction sweep run`; tasks share the packing through a file lock).
#SBATCH --job-name=friction-{dataset}-{preset}
#SBATCH --array=0-{npoints - 1}
#SBATCH --ntasks={np_}
#SBATCH --time={time_limit}
#SBATCH --output={work}/slurm-%A_%a.out
set -euo pipefail
cd {ROOT}
{os.path.join(ROOT, "tools", "friction")} sweep run {dataset} --preset {preset} --np {np_} --work {work} \\
    --csv {csv_path} --points $SLURM_ARRAY_TASK_ID --launcher "srun -n {{np}}" --lock-timeout {lock_timeout:g}{
        "" if engine == "liggghts" else f" --engine {engine}"}
"""
