"""`tools/friction sweep cost` (python/friction/sweep/cost.py): a data set's
cost in grain-steps from its table, and the new table columns
grain_steps_transient, grain_steps_window, grain_steps (rule.point_cost).

Truth not from the tool: the committed segment files of DS1 at `fast`
(results/sweep-state/ds1-fast/point_*/seg_*.json, each with the steps it
ran) and the table's grain count: per point, grains x the steps of its
segments before window_start, from window_start on, and in all, summed over
the points, must equal the tool's sums for results/ds1-fast.csv. The new
columns are checked on a row rebuilt by rule.judge from those segments.
Misuse: a missing file, a table without steps_per_segment, a NaN and a
fractional n_segments, window_start beyond n_segments, a cost column edited
by hand: each an ERROR naming the file (and the point and column), exit 1,
no traceback."""
import csv
import glob
import json
import os
import tempfile

import commands
from checklist import Checklist

check = Checklist("test_sweep_cost")
TABLE = os.path.join(commands.ROOT, "results", "ds1-fast.csv")
STATE = os.path.join(commands.ROOT, "results", "sweep-state", "ds1-fast")

with open(TABLE, newline="") as f:
    rows = list(csv.DictReader(f))
ok = [r for r in rows if r["status"] == "ok"]
# the truth from the segments: grains x steps per point (the points whose segments are committed)
truth = [0.0, 0.0, 0.0]
points_with_segments = 0
for r in ok:
    segs = sorted(glob.glob(os.path.join(STATE, f"point_{int(float(r['point'])):02d}", "seg_*.json")))
    n, start, grains = int(float(r["n_segments"])), int(float(r["window_start"])), float(r["grains"])
    if len(segs) < n:
        continue
    points_with_segments += 1
    steps = [json.load(open(s))["steps"] for s in segs[:n]]
    truth[0] += grains * sum(steps[:start])
    truth[1] += grains * sum(steps[start:])
check(points_with_segments == len(ok), f"every finished point of DS1 fast has its segments committed "
                                       f"({points_with_segments} of {len(ok)})")
truth[2] = truth[0] + truth[1]
rc, out, err = commands.run(commands.friction("sweep", "cost", TABLE, TABLE))
line = [x for x in out.splitlines() if x.startswith(f"| {TABLE} ")]
if check(rc == 0 and len(line) == 2, f"sweep cost runs ({err.strip()[-200:]})"):
    cells = [c.strip() for c in line[0].strip("|").split("|")]
    got = [float(c) for c in cells[2:5]]
    check(int(cells[1]) == len(ok), f"points {cells[1]} = the finished rows {len(ok)}")
    for name, g, t in zip(("transient", "window", "total"), got, truth):
        check(abs(g / t - 1) < 1e-3, f"{name} {g:.4g} = grains x the segments' steps {t:.4g} (printed to 4 digits)")
    check(cells[5] == "1.000", f"total against the first table 1.000 ({cells[5]})")

# --points: the cost of points 21-25 only, against the same truth from their segments
sub = [21, 22, 23, 24, 25]
want = 0.0
for r in ok:
    k = int(float(r["point"]))
    if k in sub:
        segs = sorted(glob.glob(os.path.join(STATE, f"point_{k:02d}", "seg_*.json")))[:int(float(r["n_segments"]))]
        want += float(r["grains"]) * sum(json.load(open(s))["steps"] for s in segs)
rc, out, err = commands.run(commands.friction("sweep", "cost", TABLE, "--points", ",".join(map(str, sub))))
line = [x for x in out.splitlines() if x.startswith(f"| {TABLE} ")]
cells = [c.strip() for c in line[0].strip("|").split("|")] if line else []
check(rc == 0 and cells and int(cells[1]) == 5 and abs(float(cells[4]) / want - 1) < 1e-3,
      f"--points 21..25: 5 points, total {cells[4] if cells else '?'} = their segments' {want:.4g}")
rc, out, err = commands.run(commands.friction("sweep", "cost", TABLE, "--points", "21,99"))
check(rc != 0 and "Traceback" not in err and "99" in err and "not finished" in err,
      f"--points with a point the table lacks: {err.strip()[:150]}")

# the columns of a row judged from segments: rule.point_cost inside rule.judge
from friction.sweep import config as cfg  # noqa: E402
from friction.sweep.rule import judge  # noqa: E402
from friction.sweep.segments import read_segments  # noqa: E402

r = ok[5]
k = int(float(r["point"]))
segs = read_segments(os.path.join(STATE, f"point_{k:02d}"))[:int(float(r["n_segments"]))]
pr = dict(cfg.PRESETS["fast"])
num = dict(dt=float(r["dt"]), tP=1.0)
_, row = judge(segs, pr, num)
grains = pr["N"]
start = row["window_start"]
steps = [s["steps"] for s in segs]
check(row["grain_steps_transient"] == grains * sum(steps[:start]) and
      row["grain_steps_window"] == grains * sum(steps[start:]) and
      row["grain_steps"] == grains * sum(steps),
      f"point {k}: the row's grain-steps {row['grain_steps_transient']:.4g} + {row['grain_steps_window']:.4g} = "
      f"{row['grain_steps']:.4g} (grains {grains} x the segments' steps, window from {start})")

# misuse
work = tempfile.mkdtemp(prefix="friction-cost-")


def write(name, edit):
    head = list(rows[0].keys())
    body = [dict(x) for x in rows]
    head, body = edit(head, body)
    path = os.path.join(work, name + ".csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=head, extrasaction="ignore")
        w.writeheader()
        w.writerows(body)
    return path


def set_cell(col, value, point=3):
    def edit(head, body):
        if col not in head:
            head = head + [col]
        for x in body:
            x.setdefault(col, "")
        body[point][col] = value
        return head, body
    return edit


CASES = [
    ("missing file", os.path.join(work, "none.csv"), "cannot read the table"),
    ("no steps_per_segment", write("nosteps", lambda h, b: ([c for c in h if c != "steps_per_segment"], b)),
     "no column 'steps_per_segment'"),
    ("NaN n_segments", write("nan", set_cell("n_segments", "nan")), "n_segments = nan is not a count"),
    ("fractional n_segments", write("frac", set_cell("n_segments", "12.5")), "n_segments = 12.5 is not a count"),
    ("window beyond the segments", write("beyond", set_cell("window_start", "999")), "window_start 999 > n_segments"),
    ("a cost edited by hand", write("edited", lambda h, b: set_cell("grain_steps", "1")(
        *set_cell("grain_steps_window", "1")(*set_cell("grain_steps_transient", "0")(h, b)))),
     "disagree with grains x steps_per_segment"),
]
for name, path, words in CASES:
    rc, out, err = commands.run(commands.friction("sweep", "cost", path))
    last = err.strip().splitlines()[-1] if err.strip() else ""
    check(rc != 0 and "Traceback" not in err and words in last and os.path.basename(path) in last,
          f"{name}: exit {rc}, ERROR names the file and says '{words}' ({last[:160]})")
check.finish()
