"""liggghts-friction's Python tools (docs/design.md, "The Python package").

  columns   the styles' output columns (src/core/*_columns.def) and the files generated from them
  engine    where liggghts-friction, lammps-friction and the inputs are; run() under mpirun
  tableio   the one reader and writer of sweep tables
  stats     blocks, the steady window, balances, steady(), pm()
  fits      the paper's fits (curve_fit), FitError when one fails
  plots     Figures 3b-8
  sweep     the shear sweeps: config, runner, rule, state, slurm, ...
  profiles  profiles across the gap of a sweep point
  tutorials LIGGGHTS' own tutorials with compute dissipation
  cli       the command line (python3 -m friction, tools/friction)

Library code raises FrictionError (friction.errors) and never exits.
"""
from .errors import FrictionError  # noqa: F401
