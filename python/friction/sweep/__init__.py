"""Shear sweeps: one data set (config.DATASETS) at one preset (config.PRESETS),
each point a steady-state average of inputs/in.shear's cell (docs/sweeps.md).

  config    the data sets, presets and scene numbers
  runner    Sweep: the work directory, the packing, the points, the table
  rule      when a point is done, and its row (the steady rule)
  segments  a segment's printed values and the seg_KK.json files
  restart   checks of LIGGGHTS' restart files
  schema    the table's columns (an API)
  lock      the work directory's pack.lock (who holds it, a timeout)
  state     save and restore a sweep's progress (results/sweep-state/)
  slurm     the Slurm array job
  cli       the command line (tools/friction sweep ..., tools/friction table)

The names below are the sweep's library interface (tests, benchmarks).
"""
from ..files import BadFile, read_json, write_json  # noqa: F401
from ..stats import average, balances, decumulate, steady_window, window_balances  # noqa: F401
from ..tableio import fmt_cell  # noqa: F401
from . import config  # noqa: F401
from .errors import PointSkipped, SweepError  # noqa: F401
from .restart import pack_atoms, restart_problem  # noqa: F401
from .runner import Sweep, fmt_time  # noqa: F401
from .schema import COMPUTE_EXTRAS, COMPUTE_MEANS, TABLE_COLUMNS  # noqa: F401
from .segments import block_from_log, errors, parse_pairs, read_segments  # noqa: F401
