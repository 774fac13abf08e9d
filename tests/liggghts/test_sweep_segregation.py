"""The sweep's size segregation columns (inputs/sweep_structure.lmp), on
LIGGGHTS and on LAMMPS, on one point of the `tiny` data set:
- truth: numpy on the grains of the point's last restart file (read back by
  the same engine and written out with write_dump: radius and y of the
  group flow): <z> of the large grains (radius > d/2) minus <z> of the small
  ones, z = |y - y_mid| / (h/2) from the extremes of the flowing grains'
  centres. The last segment's segregation_end is that value to 1e-9
  relative (the dump written with 15 digits);
- the row's segregation is the mean of the segments' means over the window,
  and segregation_end is the last segment's (not a mean);
- studies/hurley2015/segregation.py reads the same value from the file (to
  its 3 decimals);
- the sign convention of the truth itself, on hand-made layers: large
  grains in the middle give a negative index, at the walls a positive one."""
import csv
import json
import os
import subprocess
import sys

import numpy as np

import harness

from friction.engine import EXE as LIGGGHTS_EXE, LAMMPS_EXE

SWEEP = [sys.executable, "-m", "friction", "sweep"]
c = harness.Checks("test_sweep_segregation")
tmp = harness.tmpdir(prefix="sweep-segregation-")
REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
D = 1e-3  # the tiny data set's nominal diameter [m] (inputs/shear_params.lmp)


def index(radius, y):
    """The truth: <z> large - <z> small, z = |y - y_mid| / (h/2)."""
    lo, hi = y.min(), y.max()
    z = np.abs(y - 0.5 * (lo + hi)) / (0.5 * (hi - lo))
    large = radius > 0.5 * D
    return z[large].mean() - z[~large].mean()


# the sign convention, on two hand-made layers of 10 large and 10 small grains
y = np.linspace(0.0, 1.0, 20)
mid = np.abs(y - 0.5) < 0.26
c.check(index(np.where(mid, 0.6e-3, 0.4e-3), y) < 0 < index(np.where(mid, 0.4e-3, 0.6e-3), y),
        "large grains in the middle: negative; at the walls: positive")

engines = {"liggghts": LIGGGHTS_EXE}
if os.path.exists(LAMMPS_EXE):
    engines["lammps"] = LAMMPS_EXE
for engine, exe in engines.items():
    work = os.path.join(tmp, engine)
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--engine", engine, "--work", work,
                                "--csv", work + ".csv", "--points", "0"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    if not c.check(p.returncode == 0, f"{engine}: the tiny sweep runs point 0 (exit {p.returncode})"):
        print(p.stdout[-3000:])
        continue
    with open(work + ".csv") as f:
        row = next(csv.DictReader(f))
    pdir = os.path.join(work, "point_00")
    n = int(row["n_segments"])
    segs = [json.load(open(os.path.join(pdir, f"seg_{k:02d}.json"))) for k in range(n)]
    last = segs[-1]
    restart = os.path.join(pdir, f"seg_{n - 1:02d}.restart")
    dump = os.path.join(tmp, f"{engine}.dump")
    script = os.path.join(tmp, f"{engine}.in")
    with open(script, "w") as f:
        if engine == "lammps":  # LAMMPS needs a pair style to write a dump; the granular one of the file
            f.write("newton off\n")
        f.write(f"read_restart {restart}\n")
        if engine == "lammps":
            f.write("pair_style gran/hertz/history 1 NULL 1 NULL 0.5 0\npair_coeff * *\n")
        # all digits (LIGGGHTS 3.8 takes the whole line's format, LAMMPS the floats')
        fmt = "format float %.15g" if engine == "lammps" else 'format "%d %.15g %.15g"'
        f.write(f"write_dump flow custom {dump} id radius y modify {fmt}\n")
    q = subprocess.run([exe, "-in", script, "-log", "none", "-screen", "none"], capture_output=True, text=True, errors="replace")
    if not c.check(q.returncode == 0 and os.path.exists(dump), f"{engine}: the last restart read back and dumped"):
        print(q.stdout[-2000:], q.stderr[-2000:])
        continue
    a = np.loadtxt(dump, skiprows=9)
    truth = index(a[:, 1], a[:, 2])
    c.check(abs(last["segregation_end"] - truth) <= 1e-9 * max(1e-3, abs(truth)),
            f"{engine}: segregation_end {last['segregation_end']:.12g} = numpy on the restart's grains {truth:.12g}")
    ws = int(row["window_start"])
    mean = float(np.mean([s["segregation"] for s in segs[ws:]]))
    c.check(abs(float(row["segregation"]) - mean) <= 1e-9 * max(1e-3, abs(mean))
            and abs(float(row["segregation_end"]) - last["segregation_end"]) <= 1e-8,  # (the table's 10 digits)
            f"{engine}: the row: window mean {float(row['segregation']):.9g} (segments {ws}..{n - 1}: {mean:.9g}), "
            f"end {float(row['segregation_end']):.9g}")
    c.check(all(-1.0 < s["segregation"] < 1.0 for s in segs), f"{engine}: every segment's mean in (-1, 1)")
    # studies/hurley2015/segregation.py, for states older than the column: the same value from the file
    study = os.path.join(REPO, "studies", "hurley2015", "segregation.py")
    q = subprocess.run([sys.executable, study, "--engine", engine, restart], capture_output=True, text=True, errors="replace",
                       env=dict(os.environ, PYTHONPATH=os.pathsep.join(
                           [os.path.join(REPO, "python"), os.path.dirname(study)])))
    cells = [ln.split("|")[2].split("±")[0] for ln in q.stdout.splitlines() if restart in ln]
    c.check(q.returncode == 0 and len(cells) == 1 and abs(float(cells[0]) - truth) <= 5e-4,
            f"{engine}: segregation.py on the restart: {cells} (its 3 decimals of {truth:.6f})")

c.done()
