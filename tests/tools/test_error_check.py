"""studies/hurley2015/error_check.py: the reduced chi-squared of a table's
values around a smooth fit in log I. Truth: synthetic tables whose scatter is
known. 40 points on phi(I) = 0.55 - 0.02 L - 0.003 L^2, L = ln I (a
polynomial the cubic fit holds exactly), with Gaussian noise sigma = 1e-3
(fixed seed):
- quoted errors = sigma: chi2/dof within 1 +- 3 sqrt(2/36) (its sd at 36 dof);
- quoted errors = sigma / 2: chi2/dof near 4, above 1 + 6 sqrt(2/36) x 4;
- a range with too few points is left out and said; a table lacking the
  column, one line naming it."""
import csv
import math
import os
import tempfile

import numpy as np

import commands
from checklist import Checklist

check = Checklist("test_error_check")


def write(path, I, y, err):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "status", "steady", "I", "phi", "phi_err"])
        for k, (a, b, e) in enumerate(zip(I, y, err)):
            w.writerow([k, "ok", 1, a, b, e])


def chi2(out):
    rows = [ln.split(" | ") for ln in out.splitlines() if ln.startswith("| ") and "phi" in ln]
    return [float(r[4]) for r in rows]


rng = np.random.default_rng(20261222)
I = np.logspace(-3, 0, 40)
sigma = 1e-3
L = np.log(I)
y = 0.55 - 0.02 * L - 0.003 * L ** 2 + rng.normal(0.0, sigma, I.size)
sd = math.sqrt(2 / 36)
with tempfile.TemporaryDirectory() as tmp:
    right, small = os.path.join(tmp, "right.csv"), os.path.join(tmp, "small.csv")
    write(right, I, y, np.full(I.size, sigma))
    write(small, I, y, np.full(I.size, sigma / 2))
    rc, out, err = commands.run(commands.study("error_check", right, small, "--quantities", "phi"))
    got = chi2(out)
    check(rc == 0 and len(got) == 2 and abs(got[0] - 1) <= 3 * sd,
          f"errors right: chi2/dof {got[:1]} within 1 +- {3 * sd:.2f}")
    check(rc == 0 and len(got) == 2 and got[1] > 4 * (1 - 3 * sd) and abs(got[1] / got[0] - 4) < 0.02,  # (printed to 2 decimals)
          f"errors halved: chi2/dof {got[1:]} = 4 x the right one's")
    rc, out, err = commands.run(commands.study("error_check", right, "--quantities", "phi", "--split", "0.0015"))
    check(rc == 0 and len(chi2(out)) == 1 and "fewer than deg + 3" in err,
          f"a range of 3 points left out, said ({err.strip()[:100]})")
    rc, out, err = commands.run(commands.study("error_check", right, "--quantities", "mu7"))
    check(rc != 0 and "Traceback" not in err and "mu7" in err, f"a missing column: {err.strip()[:120]}")
check.finish()
