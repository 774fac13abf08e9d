"""`tools/friction sweep run --target KEY=REL[,...]` and `--max-segments`
(issue 28: stopping at the target error per quantity), with the fake
LIGGGHTS of fake_sweep.py on the 3-point `tiny` data set (min_segments 3,
max_segments 3), whose mu7 segment means alternate 1 + a, 1 - a
(FAKE_LIGGGHTS_MU7_AMP), every other quantity constant (standard error 0).

Truth from the segments themselves: the relative standard error of mu7's
window mean is computed here from the segment means (the rows' mu7_err over
mu7 must be it), and
- `--target mu7=X` with X above that error at 3 segments: the points finish
  at 3 segments, targets_met 1;
- `--target mu7=Y` below what 7 segments reach, `--max-segments 7`: the points run
  7 segments and stop short, targets_met 0, the row's error above Y;
- `--target phi=1e-6` (phi constant: error 0) with mu7 noisy: finishes at 3
  (only the named quantities count);
- without --target the preset's rel_err (1.0 for tiny) applies: targets_met 1.
Misuse: an unknown key, a key without a standard error, a value that is not
a number, 0, 1.5, a repeated key, a part without '=', --max-segments below
min_segments: each a one-line `friction sweep: --target ...` error, exit 1."""
import csv
import os
import tempfile

import commands
from checklist import Checklist
from fake_sweep import Env

check = Checklist("test_sweep_targets")
AMP = 0.1
tmp = tempfile.mkdtemp(prefix="friction-sweep-targets-")
e = Env(tmp)
e.env = dict(e.env, FAKE_LIGGGHTS_MU7_AMP=repr(AMP))


def rows(path):
    with open(path) as f:
        return {int(r["point"]): r for r in csv.DictReader(f)}


def last(out):
    lines = [x for x in out.splitlines() if x.strip()]
    return lines[-1] if lines else ""


def run(name, *extra):
    w = e.work(name)
    rc, out = e.sweep("run", w, *extra)
    return rc, out, (rows(w + ".csv") if os.path.exists(w + ".csv") else {})


rc, out, r = run("default")
check(rc == 0 and len(r) == 3 and all(x["targets_met"] == "1" and x["n_segments"] == "3" for x in r.values()),
      f"no --target: the preset's rel_err (tiny: 1.0), met at 3 segments ({[x.get('targets_met') for x in r.values()]})")
if r:
    x = r[0]
    start, n = int(x["window_start"]), int(x["n_segments"])
    blocks = [1.0 + AMP * (-1) ** k for k in range(start, n)]
    mean = sum(blocks) / len(blocks)
    print(f"window from {start}: blocks {blocks}, row mu7 {x['mu7']} +- {x['mu7_err']}")
    rel3 = float(x["mu7_err"]) / float(x["mu7"])
    sd = (sum((b - mean) ** 2 for b in blocks) / (len(blocks) - 1)) ** 0.5
    check(abs(rel3 - sd / len(blocks) ** 0.5 / mean) < 1e-9,
          f"the row's relative error {rel3:.6g} = the segment means' standard error over the mean "
          f"{sd / len(blocks) ** 0.5 / mean:.6g}")
    check(abs(float(x["mu7"]) - mean) < 1e-12 and rel3 > 0,
          f"the row's mu7 {float(x['mu7']):.6g} is the mean of its window's segment means {mean:.6g}, its "
          f"relative error {rel3:.3g} > 0")
    rc, out, r = run("loose", "--target", f"mu7={2 * rel3:.6g}")
    check(rc == 0 and all(y["n_segments"] == "3" and y["targets_met"] == "1" for y in r.values()),
          f"--target mu7={2 * rel3:.3g} (above the error at 3 segments): finished at 3, targets met")
    rc, out, r = run("tight", "--target", f"mu7={rel3 / 100:.6g}", "--max-segments", "7")
    check(rc == 0 and all(y["n_segments"] == "7" and y["targets_met"] == "0" and
                          float(y["mu7_err"]) / float(y["mu7"]) > rel3 / 100 for y in r.values()),
          f"--target mu7={rel3 / 100:.3g} --max-segments 7: ran 7 segments, stopped short (targets_met "
          f"{[y.get('targets_met') for y in r.values()]}, segments {[y.get('n_segments') for y in r.values()]})")
    rc, out, r = run("phi", "--target", "phi=1e-6")
    check(rc == 0 and all(y["n_segments"] == "3" and y["targets_met"] == "1" for y in r.values()),
          "--target phi=1e-6 (phi constant): only the named quantity counts, finished at 3")

for bad, words in (("nosuch=0.01", "'nosuch' is not a quantity with a standard error"),
                   ("dataset=0.01", "'dataset' is not a quantity with a standard error"),
                   ("mu7=abc", "the target is a relative standard error, a number"),
                   ("mu7=0", "give a relative standard error in (0, 1)"),
                   ("mu7=1.5", "give a relative standard error in (0, 1)"),
                   ("mu7=0.01,mu7=0.02", "'mu7' given twice"),
                   ("mu7", "'mu7' is not KEY=REL")):
    rc, out, _ = run("bad" + str(abs(hash(bad)) % 10000), "--target", bad)
    line = last(out)
    check(rc != 0 and "Traceback" not in out and line.startswith("friction sweep: --target") and words in line,
          f"--target {bad}: {line[:150]}")
rc, out, _ = run("badmax", "--max-segments", "2")
check(rc != 0 and "Traceback" not in out and "--max-segments 2: at least the preset's min_segments (3)" in last(out),
      f"--max-segments 2: {last(out)[:150]}")
check.finish()
