"""The per-point time step of preset `quick` (issue 28: a cheaper strain at
low I), on the 3-point `tiny` data set at `tiny-quick` (tiny's cell with
quick's rule), on LIGGGHTS:
- point 0 (walls slower than sqrt(P/rho)/2) runs at dt_slow = 0.075 t_c,
  points 1 and 2 at the preset's 0.05 t_c: the truth is the time step the
  engine prints (its `compute dissipation` line), whose ratio between the
  points must be 0.075/0.05, and the table's dt column must be the engine's;
- the engine's time-step guard stays silent at every point (no "coarser
  than t_c/10" warning): the rule's bound is the guard's own;
- each segment of points 0 and 1 is still seg_strain of strain as the
  engine's walls measure it (steps x the engine's dt x the walls' relative
  speed / gap), at both time steps: the steps per segment follow the
  point's dt (point 2 dilates, its gap grows by ~10 %);
- gamma* is calibrated at each point's time step (its own restitution cache),
  so the row's gstar differs between the time steps;
- the same work directory continued at preset `tiny` (same packing and
  preset time step) refuses point 0 by name (it ran at another dt) and
  leaves it out of that table, as `table --rebuild` does; so are its
  segments when its row is gone (an interrupted point), and at its own
  preset the row is made again from them, the same."""
import csv
import json
import os
import re
import subprocess
import sys

import harness

from friction.engine import LAMMPS_EXE

SWEEP = [sys.executable, "-m", "friction", "sweep"]
c = harness.Checks("test_sweep_quick")
tmp = harness.tmpdir(prefix="sweep-quick-")
engines = ["liggghts"] + (["lammps"] if os.path.exists(LAMMPS_EXE) else [])
for engine in engines:
    work = os.path.join(tmp, engine)
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny-quick", "--engine", engine, "--work", work, "--csv", work + ".csv"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    if not c.check(p.returncode == 0, f"{engine}: the tiny-quick sweep runs (exit {p.returncode})"):
        print(p.stdout[-3000:])
        continue
    with open(work + ".csv") as f:
        rows = {int(r["point"]): r for r in csv.DictReader(f)}
    c.check(sorted(rows) == [0, 1, 2] and all(r["status"] == "ok" for r in rows.values()), f"{engine}: 3 rows ok")
    DT = re.compile(r"^compute dissipation: dt (\S+) = t_c/", re.M)
    engine_dt = {}
    for k in range(3):
        pdir = os.path.join(work, f"point_{k:02d}")
        logs = sorted(n for n in os.listdir(pdir) if n.startswith("log.seg_") and not n.endswith(".screen"))
        texts = [open(os.path.join(pdir, n), errors="replace").read() for n in logs]
        dts = {float(m) for t in texts for m in DT.findall(t)}
        c.check(len(dts) == 1 and len(logs) == int(rows[k]["n_segments"]),
                f"{engine}: point {k}: one time step in its {len(logs)} segment logs ({sorted(dts)})")
        engine_dt[k] = dts.pop() if dts else float("nan")
        c.check(not any("coarser than t_c/10" in t for t in texts), f"{engine}: point {k}: the engine's time-step guard is silent")
        row_dt = float(rows[k]["dt"])
        c.check(abs(row_dt - engine_dt[k]) <= 5e-4 * engine_dt[k],  # the engine prints 4 significant digits
                f"{engine}: point {k}: the table's dt {row_dt:.6g} is the engine's {engine_dt[k]:.4g}")
        for n in range(int(rows[k]["n_segments"]) if k < 2 else 0):  # (point 2 dilates: its gap grows 10 %)
            seg = json.load(open(os.path.join(pdir, f"seg_{n:02d}.json")))
            c.check(abs(seg["strain"] - 0.25) <= 0.02, f"{engine}: point {k} segment {n}: {seg['strain']:.4f} strain (0.25)")
    ratio = engine_dt[0] / engine_dt[1]
    c.check(abs(ratio - 0.075 / 0.05) <= 1e-3, f"{engine}: point 0 runs at 1.5 x point 1's dt (engine: {ratio:.5f})")
    c.check(abs(engine_dt[2] - engine_dt[1]) <= 5e-4 * engine_dt[1], f"{engine}: points 1 and 2 run at the preset's dt")
    own = {k: json.load(open(os.path.join(work, f"point_{k:02d}", "point.json"))) for k in range(3)}
    c.check([own[k].get("dtfrac") for k in range(3)] == [0.075, 0.05, 0.05] and rows[0]["dtfrac"] == "0.075",
            f"{engine}: each point's row holds its dtfrac ({[own[k].get('dtfrac') for k in range(3)]})")
    c.check(rows[0]["gstar"] != rows[1]["gstar"] and os.path.exists(os.path.join(work, "restitution_dtfrac0.075.json")),
            f"{engine}: gamma* calibrated per time step ({rows[0]['gstar']} at 0.075, {rows[1]['gstar']} at 0.05)")
    # the same work directory at preset tiny: point 0 is refused, and left out of that table; 1 and 2 kept
    x = os.path.join(tmp, engine + "-x.csv")
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--engine", engine, "--work", work, "--csv", x],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    said = [line for line in p.stdout.splitlines() if "another preset" in line]
    c.check(p.returncode != 0 and "Traceback" not in p.stdout and "point 0: skipped" in p.stdout
            and "point 1: skipped" not in p.stdout and "point 2: skipped" not in p.stdout and "dt / t_c 0.05" in p.stdout,
            f"{engine}: continued at preset tiny: point 0 alone refused by name ({said[:1]})")
    with open(x) as f:
        xrows = {int(r["point"]): r for r in csv.DictReader(f)}
    c.check(sorted(xrows) == [1, 2] and all(r["preset"] == "tiny" for r in xrows.values()),
            f"{engine}: that table holds points 1 and 2 only ({sorted(xrows)})")
    # `table --rebuild` at preset tiny: point 0 skipped, not relabelled
    p = subprocess.run([sys.executable, "-m", "friction", "table", "tiny", "--preset", "tiny", "--work", work, "--csv",
                        x, "--rebuild"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    with open(x) as f:
        xrows = {int(r["point"]): r for r in csv.DictReader(f)}
    c.check("Traceback" not in p.stdout and sorted(xrows) == [1, 2] and "another preset" in p.stdout,
            f"{engine}: table --rebuild at preset tiny leaves point 0 out ({sorted(xrows)})")
    # a point whose row is gone (interrupted before point.json): its segments are refused too
    os.remove(os.path.join(work, "point_00", "point.json"))
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--engine", engine, "--work", work, "--csv", x,
                                "--points", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors="replace")
    c.check(p.returncode != 0 and "its segment 0 ran at dt" in p.stdout and "another preset" in p.stdout
            and not os.path.exists(os.path.join(work, "point_00", "point.json")),
            f"{engine}: point 0's segments without its row: refused at preset tiny, nothing written")
    # and back at its own preset the point is made again from its segments, at its own dt
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny-quick", "--engine", engine, "--work", work, "--csv",
                                work + ".csv", "--points", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, errors="replace")
    back = json.load(open(os.path.join(work, "point_00", "point.json"))) if p.returncode == 0 else {}
    c.check(back.get("dtfrac") == 0.075 and back.get("n_segments") == own[0]["n_segments"]
            and back.get("mu7") == own[0]["mu7"],
            f"{engine}: at tiny-quick point 0's row is made again from its segments (mu7 {back.get('mu7')})")
c.done()
