"""--warm-start from a size-segregated neighbour (docs/sweeps.md, "Size
segregation"), on the fake LIGGGHTS of fake_sweep.py (3-point `tiny` data
set, chained 2, 1, 0), whose segments print the segregation of
$FAKE_LIGGGHTS_SEGREGATION. Truths: the fake's printed value and the rule
stated in python/friction/sweep/runner.py (SEGREGATED):
- a neighbour at -0.12 (beyond SEGREGATED = 0.06): points 1 and 0 start warm
  with a WARNING naming the point, its source and the value, and start.json
  records the inherited segregation; the rows carry segregation and
  segregation_end = -0.12 (the window mean of the printed segment means);
- a neighbour at -0.03 (a mixed cell): warm starts, no warning."""
import csv
import json
import os
import tempfile

from checklist import Checklist
from fake_sweep import Env

from friction.sweep.runner import SEGREGATED

check = Checklist("test_sweep_segregated_start")
tmp = tempfile.mkdtemp(prefix="friction-sweep-segregated-")
e = Env(tmp)
check(0.03 < SEGREGATED < 0.12, f"the threshold {SEGREGATED} lies between the two cases")
for value, warned in ((-0.12, True), (-0.03, False)):
    w = e.work(f"s{abs(value)}")
    rc, out = e.sweep("run", w, "--warm-start", "--points", "2,1,0",
                      env=dict(e.env, FAKE_LIGGGHTS_SEGREGATION=repr(value)))
    check(rc == 0, f"segregation {value}: the chain runs (exit {rc})")
    if rc:
        print(out[-2000:])
        continue
    warnings = [ln for ln in out.splitlines() if "WARNING: point" in ln and "size-segregated" in ln]
    if warned:
        ok = (len(warnings) == 2 and any("point 1 starts" in x and "point 2's segregation -0.120" in x for x in warnings)
              and any("point 0 starts" in x and "point 1's segregation -0.120" in x for x in warnings))
        check(ok, f"segregation {value}: a WARNING for points 1 and 0, naming source and value: {warnings}")
    else:
        check(not warnings, f"segregation {value}: no warning ({warnings})")
    starts = {k: json.load(open(os.path.join(w, f"point_{k:02d}", "start.json"))) for k in (1, 0)}
    check(all(s.get("point") == k + 1 and abs(s.get("segregation", 9) - value) < 1e-12 for k, s in starts.items()),
          f"segregation {value}: start.json of points 1, 0 records the source and its segregation: {starts}")
    with open(w + ".csv") as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 3 and all(abs(float(r["segregation"]) - value) < 1e-9 and
                                 abs(float(r["segregation_end"]) - value) < 1e-9 for r in rows),
          f"segregation {value}: every row's segregation and segregation_end is the printed value")
check.finish()
