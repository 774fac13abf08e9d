"""A sweep on LAMMPS (`tools/friction sweep run --engine lammps`, issue 28):
the 3-point `tiny` data set at preset `tiny` (300 grains) run by
lammps-friction with inputs/lammps/sweep_pack.lmp and sweep_segment.lmp.

- it runs: 3 points ok, the table's header is the schema, its engine column
  says lammps, I rises with its target and is within a factor 2 of it (the
  tiny cell's I is not the target's: seen +22 .. +47 %), the cost
  columns equal grains x steps_per_segment x n_segments;
- the restart files it keeps are complete LAMMPS files by restart_problem
  (ends with LAMMPS' magic string, its PERPROC chunks hold every grain), and
  a copy cut short, or cut and given the magic string, is found;
- run again, it resumes: no point is run again (the rows unchanged);
- the same work directory with --engine liggghts: an error naming the engine
  it was packed on;
- a data set with rolling resistance (ds3) on LAMMPS: an error naming the
  rolling model (inputs/lammps/contact_law.lmp has none);
- the Slurm script carries --engine lammps.
Skipped (exit 77) without lammps-friction."""
import csv
import glob
import os
import subprocess
import sys
import tempfile

import lmp_harness as h
from friction.sweep.restart import restart_problem
from friction.sweep.schema import TABLE_COLUMNS

if not os.path.exists(h.LAMMPS):
    print(f"test_lammps_sweep: skipped: no {h.LAMMPS}")
    sys.exit(77)
checks = h.Checks("test_lammps_sweep")
tmp = tempfile.mkdtemp(prefix="friction-lammps-sweep-")
work, table = os.path.join(tmp, "work"), os.path.join(tmp, "tiny-lammps.csv")
env = dict(os.environ, FRICTION_TEST="1")


def sweep(*args, timeout=900):
    p = subprocess.run([sys.executable, "-m", "friction", "sweep", *args], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, errors="replace", env=env, timeout=timeout)
    return p.returncode, p.stdout


def rows():
    with open(table, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        return head, [dict(zip(head, x)) for x in r]


rc, out = sweep("run", "tiny", "--preset", "tiny", "--engine", "lammps", "--work", work, "--csv", table)
if not checks.check(rc == 0, f"the sweep runs (exit {rc}; {out.strip().splitlines()[-1] if out.strip() else ''})"):
    print(out[-3000:])
    checks.done()
head, r = rows()
checks.check(head == TABLE_COLUMNS, f"the header is the schema ({len(head)} columns)")
checks.check(len(r) == 3 and all(x["status"] == "ok" and x["engine"] == "lammps" for x in r),
             f"3 points ok, engine lammps ({[(x['status'], x['engine']) for x in r]})")
pairs = sorted((float(x["I_target"]), float(x["I"])) for x in r)
checks.check(all(0 < a[1] < b[1] for a, b in zip(pairs, pairs[1:])) and all(0.5 < i / t < 2 for t, i in pairs),
             f"I rises with its target, within a factor 2 of it (the tiny cell's wall speed comes from the "
             f"packing's gap: {[(t, round(i, 4)) for t, i in pairs]})")
checks.check(all(float(x["grain_steps"]) == float(x["grains"]) * float(x["steps_per_segment"]) *
                 float(x["n_segments"]) for x in r), "grain_steps = grains x steps_per_segment x n_segments")
kept = sorted(glob.glob(os.path.join(work, "point_*", "seg_*.restart")))
natoms = 300
problems = [restart_problem(p, None, "lammps") for p in kept]
checks.check(len(kept) == 3 and problems == [None] * 3, f"the kept restart files are complete ({problems})")
if kept:
    data = open(kept[0], "rb").read()
    cut = os.path.join(tmp, "cut.restart")
    open(cut, "wb").write(data[:int(0.9 * len(data))])
    p1 = restart_problem(cut, None, "lammps")
    open(cut, "wb").write(data[:int(0.9 * len(data))] + b"LammpS RestartT\0")
    p2 = restart_problem(cut, None, "lammps")
    checks.check(p1 and "magic string" in p1 and p2 and "complete atom data" in p2,
                 f"a file cut short is found ({p1}; with the magic string appended: {p2})")
    checks.check(restart_problem(kept[0], natoms + 1, "lammps") is not None,
                 "a complete file with another grain count is found")
before = r
rc, out = sweep("run", "tiny", "--preset", "tiny", "--engine", "lammps", "--work", work, "--csv", table)
_, after = rows()
checks.check(rc == 0 and after == before and "segment 0" not in out, f"run again: resumed, nothing run (exit {rc})")
rc, out = sweep("run", "tiny", "--preset", "tiny", "--engine", "liggghts", "--work", work, "--csv", table)
last = out.strip().splitlines()[-1] if out.strip() else ""
checks.check(rc != 0 and "Traceback" not in out and "packed and run on lammps, not liggghts" in last,
             f"--engine liggghts on a LAMMPS work directory: {last[:160]}")
rc, out = sweep("run", "ds3", "--preset", "tiny", "--engine", "lammps", "--work", os.path.join(tmp, "ds3"))
last = out.strip().splitlines()[-1] if out.strip() else ""
checks.check(rc != 0 and "Traceback" not in out and "rolling resistance" in last and "--engine lammps" in last,
             f"ds3 on LAMMPS: {last[:160]}")
rc, out = sweep("slurm", "tiny", "--preset", "tiny", "--engine", "lammps", "--work", work, "--csv", table)
checks.check(rc == 0 and "--engine lammps" in out, "the Slurm script carries --engine lammps")
checks.done()
