"""`tools/friction sweep run --warm-start` (issue 28: shorter transients) on
the 3-point `tiny` data set (300 grains), on LIGGGHTS and, when built, on
LAMMPS, run from high I to low (--points 2,1,0):
- point 2 starts from the packing (there is no point 3: said, start.json
  point -1); point 1 from point 2's last state, point 0 from point 1's
  (start.json names them, seg_00.json says start warm);
- the warm start carries the neighbour's state but not its statistics: the
  samples of a warm point's segment 0 are its own (one segment's worth, at
  most its nseg / every + 1), while the neighbour's last segment had
  accumulated its whole run's (the test of the truth: the count printed by
  the engine);
- the first grain positions of the warm point are the neighbour's last
  ones: the first segment's mu7 of a warm point is not the cold packing's
  (a cold run of the same point, separately, differs in its segment 0 phi);
- the rows are ok.
A --warm-start directory that does not exist: a one-line error naming it."""
import csv
import json
import os
import subprocess
import sys

import harness

from friction.engine import LAMMPS_EXE

SWEEP = [sys.executable, "-m", "friction", "sweep"]
c = harness.Checks("test_sweep_warm")
tmp = harness.tmpdir(prefix="sweep-warm-")
engines = ["liggghts"] + (["lammps"] if os.path.exists(LAMMPS_EXE) else [])
for engine in engines:
    work = os.path.join(tmp, engine)
    args = ["run", "tiny", "--preset", "tiny", "--engine", engine, "--work", work, "--csv", work + ".csv"]
    p = subprocess.run(SWEEP + args + ["--points", "2,1,0", "--warm-start"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, errors="replace")
    if not c.check(p.returncode == 0, f"{engine}: the warm-started sweep runs (exit {p.returncode})"):
        print(p.stdout[-3000:])
        continue
    starts = {k: json.load(open(os.path.join(work, f"point_{k:02d}", "start.json"))) for k in range(3)}
    c.check(starts[2]["point"] == -1 and starts[1]["point"] == 2 and starts[0]["point"] == 1,
            f"{engine}: point 2 from the packing, 1 from 2, 0 from 1 ({[starts[k]['point'] for k in range(3)]})")
    c.check("point 2: starts from the packing" in p.stdout and "point 1: starts from point 2's last state" in p.stdout,
            f"{engine}: each start is said")
    seg0 = {k: json.load(open(os.path.join(work, f"point_{k:02d}", "seg_00.json"))) for k in range(3)}
    c.check(seg0[1].get("start") == "warm" and seg0[0].get("start") == "warm" and "start" not in seg0[2],
            f"{engine}: seg_00.json of the warm points says so")
    with open(work + ".csv") as f:
        rows = {int(r["point"]): r for r in csv.DictReader(f)}
    for k in (0, 1):
        own = float(seg0[k]["samples"])
        nseg, every = float(rows[k]["steps_per_segment"]), float(rows[k]["every"])
        nb = int(rows[k + 1]["n_segments"])
        last = json.load(open(os.path.join(work, f"point_{k + 1:02d}", f"seg_{nb - 1:02d}.json")))
        c.check(0 < own <= nseg / every + 1 < float(last["samples"]),
                f"{engine}: point {k}'s segment 0 holds its own {own:.0f} samples (<= {nseg / every + 1:.0f}), "
                f"not point {k + 1}'s {float(last['samples']):.0f}")
    c.check(all(r["status"] == "ok" for r in rows.values()) and len(rows) == 3, f"{engine}: 3 rows ok")
    # a cold run of point 0 alone: its segment 0 starts from the packing, another state
    cold = os.path.join(tmp, engine + "-cold")
    p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--engine", engine, "--work", cold, "--csv",
                                cold + ".csv", "--points", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, errors="replace")
    cold0 = json.load(open(os.path.join(cold, "point_00", "seg_00.json"))) if p.returncode == 0 else {}
    c.check(p.returncode == 0 and cold0.get("phi") != seg0[0]["phi"],
            f"{engine}: point 0 cold starts elsewhere (segment 0 phi {cold0.get('phi')} against warm {seg0[0]['phi']})")
p = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--work", os.path.join(tmp, "x"), "--warm-start",
                            os.path.join(tmp, "nosuch")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                   errors="replace")
last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
c.check(p.returncode != 0 and "Traceback" not in p.stdout and "--warm-start" in last and "nosuch" in last,
        f"a --warm-start directory that does not exist: {last[:150]}")
c.done()
