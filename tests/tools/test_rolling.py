"""`tools/friction rolling` (python/friction/rolling.py): DS3 against DS1.

A synthetic DS3 table is made from the committed DS1 `fast` table (its rows
with rolling = epsd2, mu_roll = 0.1 and rolling columns set here), so every
number the report prints is known: mu_t = mu6 - mu_n - mu_s - mu_r, the
share mu_r / mu6, DS1's mu at the same I (the row's own when I is DS1's), the
checks' verdicts (a point set outside the Eq. 6 tolerance fails and the exit
status is 1). Misuse: DS1's table as --ds3 (no rolling columns), a DS3 table
whose rolling model is off, a NaN cell (the row is left out, named), an
interrupted table (no finished rows)."""
import csv
import math
import os
import re
import tempfile

import commands
from checklist import Checklist

check = Checklist("test_rolling")
DS1 = os.path.join(commands.ROOT, "results", "ds1-fast.csv")
work = tempfile.mkdtemp(prefix="friction-rolling-")
rows = list(csv.DictReader(open(DS1)))
ROLLING = {"mu_r": 0.1, "mu_r_err": 0.001, "mu_r_std": 0.01}


def ds3(path, edit=None, model="epsd2"):
    header = list(rows[0].keys()) + [k for k in ("mu_r", "mu_r_err", "mu_r_std", "rolling", "mu_roll")
                                     if k not in rows[0]]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header)
        w.writeheader()
        for k, r in enumerate(rows):
            r = dict(r, dataset="ds3", rolling=model, mu_roll="0.1", **{a: repr(b) for a, b in ROLLING.items()})
            r["mu6"] = repr(float(r["mu6"]) + 0.1)  # the rolling term is in Eq. 6's total
            if edit:
                edit(k, r)
            w.writerow(r)
    return path


def run(ds3_path, out):
    return commands.run(commands.friction("rolling", "--ds1", DS1, "--ds3", ds3_path, "--out", out))


# 1. a good table: the report's numbers are the table's
path = ds3(os.path.join(work, "ds3.csv"), edit=lambda k, r: r.update(r_eq6="0.001", r_eq6_err="0.001",
                                                                      r_energy="0.001", r_energy_err="0.0005"))
out = os.path.join(work, "out")
rc, stdout, err = run(path, out)
check(rc == 0 and "Traceback" not in err, f"rolling exits 0 ({err.strip()[-300:]})")
for name in ("rolling_mu", "rolling_decomposition", "rolling_state"):
    p = os.path.join(out, name + ".png")
    check(os.path.exists(p) and os.path.getsize(p) > 10000, f"{name}.png written")
md = open(os.path.join(out, "rolling.md")).read() if os.path.exists(os.path.join(out, "rolling.md")) else ""
lines = [l for l in md.splitlines() if re.match(r"\| [0-9.e-]+ \|", l)]
ok_rows = [r for r in rows if r["status"] == "ok"]
check(len(lines) == len(ok_rows), f"one line per finished point ({len(lines)} of {len(ok_rows)})")
bad = []
for line in lines:
    cells = [c.strip() for c in line.strip("|").split("|")]
    i = float(cells[0])
    r = min(ok_rows, key=lambda r: abs(math.log(float(r["I"]) / i)))
    mu6 = float(r["mu6"]) + 0.1
    mu_t = mu6 - float(r["mu_n"]) - float(r["mu_s_actual"]) - 0.1
    want = {"mu_t": f"{mu_t:.4f}", "mu_r": "0.1000", "share": f"{0.1 / mu6:.1%}", "mu1": f"{float(r['mu7_of_means']):.4f}"}
    got = {"mu_t": cells[5], "mu_r": cells[6], "share": cells[7], "mu1": cells[2]}
    if r["steady"] == "1":
        want.update(Z1=f"{float(r['Z']):.3f}", phi1=f"{float(r['phi']):.4f}")
        got.update(Z1=cells[9], phi1=cells[11])
    if r["steady"] != "1":
        want["mu1"] = got["mu1"]  # DS1's unsteady points are not interpolated from
    if want != got or (r["steady"] == "1" and cells[15] != "ok"):
        bad.append((i, want, got, cells[15]))
check(not bad, f"every line's mu_t, mu_r, share, DS1's mu and verdict are the table's ({bad[:2]})")
check("of Eq. 6's mu" in md and "pass." in md, "the summary lines")

# 2. a point outside the Eq. 6 tolerance fails, named, exit 1
first_i = float(ok_rows[0]["I"])
path = ds3(os.path.join(work, "ds3-fail.csv"), edit=lambda k, r: r.update(
    r_eq6="0.05" if k == 0 else "0.001", r_eq6_err="0.001", r_energy="0.001", r_energy_err="0.0005", steady="1"))
rc, stdout, err = run(path, os.path.join(work, "out-fail"))
check(rc == 1 and "FAIL: Eq. 6" in stdout and f"failed at I = {first_i:.3g}" in stdout,
      f"a point at r_eq6 = 5 % fails, named, exit 1 (rc {rc})")
# a large error does not excuse it: 2 sigma only where sigma <= tol / 2
path = ds3(os.path.join(work, "ds3-sigma.csv"), edit=lambda k, r: r.update(
    r_eq6="0.03" if k == 0 else "0.001", r_eq6_err="0.02" if k == 0 else "0.001", r_energy="0.001",
    r_energy_err="0.0005", steady="1"))
rc, stdout, err = run(path, os.path.join(work, "out-sigma"))
check(rc == 1 and "FAIL: Eq. 6" in stdout, f"r_eq6 3 % +- 2 % is not within 2 % (its error exceeds tol / 2) (rc {rc})")

# 3. misuse
rc, stdout, err = run(DS1, os.path.join(work, "out-ds1"))
check(rc == 1 and "--ds3" in err and "mu_r" in err and "Traceback" not in err,
      f"DS1's table as --ds3: an error naming the missing column ({err.strip()[-200:]})")
path = ds3(os.path.join(work, "ds3-off.csv"), model="off")
rc, stdout, err = run(path, os.path.join(work, "out-off"))
check(rc == 1 and "rolling model is off" in err, f"a table whose rolling model is off is refused ({err.strip()[-200:]})")
path = ds3(os.path.join(work, "ds3-nan.csv"), edit=lambda k, r: r.update(mu_r="nan") if k == 3 else None)
rc, stdout, err = run(path, os.path.join(work, "out-nan"))
check(rc == 0 and "warning" in err and "mu_r = nan" in err and "left out" in err,
      f"a NaN cell: that row left out, named ({err.strip()[-200:]})")
path = ds3(os.path.join(work, "ds3-running.csv"), edit=lambda k, r: r.update(status="running"))
rc, stdout, err = run(path, os.path.join(work, "out-running"))
check(rc == 1 and "no finished points" in err, f"an interrupted table: no finished points ({err.strip()[-200:]})")
check.finish()
