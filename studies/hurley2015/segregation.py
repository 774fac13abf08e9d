#!/usr/bin/python3
"""The size segregation of the flowing grains in sweep restart files: the
index of the table's `segregation` column (docs/sweeps.md, "Table"), from
the grains themselves, for states written before the column existed.

  tools/friction studies/hurley2015/segregation.py [--engine lammps] RESTART [RESTART ...] [--md FILE]

Each restart file is read back by the engine that wrote it (FRICTION_EXE,
FRICTION_LAMMPS_EXE) and its group flow written out (radius, y); then
segregation = <z> of the large grains (radius > d~/2) - <z> of the small
ones, z = |y - y_mid| / (h/2) from the extremes of the flowing grains'
centres, with its standard error from the grains' scatter (grains taken as
independent). One markdown row per file: the file, the index +- its error,
the grains."""
import argparse
import math
import os
import subprocess
import tempfile

import numpy as np

from friction.engine import EXE, LAMMPS_EXE
from friction.scene import SCENE
from markdown import emit


def grains(restart, engine):
    """(radius, y) of the group flow of a restart file, all digits."""
    with tempfile.TemporaryDirectory() as tmp:
        script, dump = os.path.join(tmp, "in"), os.path.join(tmp, "grains.txt")
        with open(script, "w") as f:
            if engine == "lammps":  # newton as the sweep's; a pair style, so that write_dump can set up
                f.write(f"newton off\nread_restart {restart}\npair_style gran/hertz/history 1 NULL 1 NULL 0.5 0\n"
                        f"pair_coeff * *\nwrite_dump flow custom {dump} id radius y modify format float %.15g\n")
            else:  # LIGGGHTS 3.8 takes one format for the whole line
                f.write(f"read_restart {restart}\nwrite_dump flow custom {dump} id radius y "
                        f"modify format \"%d %.15g %.15g\"\n")
        exe = LAMMPS_EXE if engine == "lammps" else EXE
        p = subprocess.run([exe, "-in", script, "-log", "none", "-screen", "none"], capture_output=True, text=True,
                           errors="replace")
        if p.returncode != 0 or not os.path.exists(dump):
            raise SystemExit(f"segregation.py: {restart}: {os.path.basename(exe)} could not read it back "
                             f"(exit {p.returncode}; a {engine} restart file of a sweep? --engine)")
        a = np.loadtxt(dump, skiprows=9, ndmin=2)
    return a[:, 1], a[:, 2]


def index(radius, y, d):
    """(segregation, standard error): <z> large - <z> small."""
    lo, hi = y.min(), y.max()
    z = np.abs(y - 0.5 * (lo + hi)) / (0.5 * (hi - lo))
    large = radius > 0.5 * d
    zl, zs = z[large], z[~large]
    if len(zl) < 2 or len(zs) < 2:
        return math.nan, math.nan
    return float(zl.mean() - zs.mean()), float(math.sqrt(zl.var(ddof=1) / len(zl) + zs.var(ddof=1) / len(zs)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("restarts", nargs="+")
    ap.add_argument("--engine", default="liggghts", choices=("liggghts", "lammps"))
    ap.add_argument("--md", default=None)
    a = ap.parse_args(argv)
    lines = ["| restart file | segregation | grains |", "|---|---|---|"]
    for r in a.restarts:
        if not os.path.isfile(r):
            raise SystemExit(f"segregation.py: {r}: no such file")
        radius, y = grains(os.path.abspath(r), a.engine)
        s, e = index(radius, y, SCENE["d"])
        lines.append(f"| {r} | {s:+.3f} ± {e:.3f} | {len(y)} |")
    return emit("\n".join(lines) + "\n", a.md)


if __name__ == "__main__":
    raise SystemExit(main())
