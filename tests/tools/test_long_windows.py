"""studies/hurley2015/long_windows.py: early-against-late differences, the
statistical inefficiency of the blocks and the difference of two runs, on
synthetic points whose blocks are known (fixed seed). Each point's segment
files hold the cumulative means compute dissipation would print (the mean
over segments 0..n of equal sample counts), so the tool's decumulate
recovers the blocks exactly. Truths:
- run "iid": 40 points x 30 blocks of Gaussian noise (phi: 0.57 +- 0.002):
  s(m) = 1 for every m, early - late = 0;
- run "ar": the same with AR(1) blocks, correlation r = 0.5 between
  neighbours: s(m) = 1 + 2 sum_{k<m} (1 - k/m) r^k (closed form: 1.50,
  1.83, 2.23 at m = 2, 3, 5; the tool's ratio of pooled variances over 29
  blocks converges to 1.495, 1.828, 2.219, within 0.3 % of it);
- run "step": iid, blocks 1..5 of mu7 raised by 2 %: early - late = +2 %;
- the late means of "step" and "iid" differ by +0.5 % in phi (an offset of
  the whole "step" run), and by 0 in mu7.
Each estimate must lie within 3 of its own standard errors of the truth,
and those standard errors must be small enough to tell the truths apart
(s: se <= 0.15, against 1 versus 1.5-2.2; per cent differences: se <= 0.25
against 0.5-2)."""
import json
import os
import tempfile

import numpy as np
from friction import sweep

import commands
from checklist import Checklist

check = Checklist("test_long_windows")
rng = np.random.default_rng(20261222)
NPTS, NBLK = 100, 30
# every column the compute averages, constant (mean 1, no scatter), besides phi and mu7
TEMPLATE = {c: 1.0 for c in sweep.COMPUTE_MEANS}
TEMPLATE.update({c + "_std": 0.0 for c in sweep.COMPUTE_MEANS})
TEMPLATE.update(steps=1000, strain=0.5, wall_time=1.0, sigma_top_over_P=1.0, sigma_bottom_over_P=1.0,
                mu_wall=0.36, detached_fraction=0.0, mu6_of_means=1.0)


def ar1(r, n):
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for k in range(1, n):
        x[k] = r * x[k - 1] + np.sqrt(1 - r * r) * rng.standard_normal()
    return x


def write_point(work, k, phi, mu7):
    pdir = os.path.join(work, f"point_{k:02d}")
    os.makedirs(pdir)
    for n in range(len(phi)):
        seg = dict(TEMPLATE, samples=100 * (n + 1), phi=float(np.mean(phi[:n + 1])), phi_std=0.0,
                   mu7=float(np.mean(mu7[:n + 1])), mu7_std=0.0)
        with open(os.path.join(pdir, f"seg_{n:02d}.json"), "w") as f:
            json.dump(seg, f)


def rows(out):
    """{(run, quantity): cells} of the first table; {quantity: cells} of the second."""
    first, second = {}, {}
    for ln in out.splitlines():
        c = [x.strip() for x in ln.strip("|").split("|")]
        if len(c) == 8 and c[0] in ("iid", "ar", "step"):
            first[(c[0], c[2])] = c
        elif len(c) == 4 and c[0] in ("phi", "mu7"):
            second[c[0]] = c
    return first, second


def value(cell):
    v, _, e = cell.partition("±")
    return float(v), float(e)


def near(name, cell, truth, max_se):
    v, e = value(cell)
    check(abs(v - truth) <= 3 * e and e <= max_se, f"{name}: {v:+.3f} ± {e:.3f} against {truth:+.3f} "
                                                   f"(within 3 se, se <= {max_se})")


with tempfile.TemporaryDirectory() as tmp:
    works = {name: os.path.join(tmp, name) for name in ("iid", "ar", "step")}
    for k in range(NPTS):
        write_point(works["iid"], k, 0.57 + 0.002 * rng.standard_normal(NBLK), 0.36 + 0.01 * rng.standard_normal(NBLK))
        write_point(works["ar"], k, 0.57 + 0.002 * ar1(0.5, NBLK), 0.36 + 0.01 * ar1(0.5, NBLK))
        mu = 0.36 + 0.01 * rng.standard_normal(NBLK)
        mu[1:6] *= 1.02
        write_point(works["step"], k, 0.57 * 1.005 + 0.002 * rng.standard_normal(NBLK), mu)
    argv = ["--points", f"0-{NPTS - 1}", "--quantities", "phi", "mu7"]
    rc, out, err = commands.run(commands.study("long_windows", "--run", f"step={works['step']}",
                                               "--run", f"iid={works['iid']}", "--run", f"ar={works['ar']}", *argv))
    check(rc == 0, f"exit {rc}: {err.strip()[-300:]}")
    first, second = rows(out)
    check(len(first) == 6 and len(second) == 2, f"tables read: {sorted(first)} {sorted(second)}")
    if len(first) == 6 and len(second) == 2:
        for q in ("phi", "mu7"):
            for m, col in ((2, 5), (3, 6), (5, 7)):
                near(f"iid {q} s({m})", first[("iid", q)][col], 1.0, 0.15)
                s_ar = 1 + 2 * sum((1 - j / m) * 0.5 ** j for j in range(1, m))
                near(f"ar {q} s({m})", first[("ar", q)][col], s_ar, 0.15 * s_ar)
            near(f"iid {q} early - late %", first[("iid", q)][3], 0.0, 0.25)
        near("step mu7 early - late %", first[("step", "mu7")][3], 2.0, 0.25)
        near("step phi early - late %", first[("step", "phi")][3], 0.0, 0.25)
        near("late phi step - iid %", second["phi"][1], 0.5, 0.25)
        near("late mu7 step - iid %", second["mu7"][1], 0.0, 0.25)

    # misuse: a run that is not a directory; a point too short is left out, said
    rc, out, err = commands.run(commands.study("long_windows", "--run", f"x={tmp}/nowhere", *argv))
    check(rc != 0 and "--run" in err and "Traceback" not in err, f"missing directory: exit {rc}, {err.strip()}")
    write_point(os.path.join(tmp, "short"), 0, np.full(8, 0.57), np.full(8, 0.36))
    rc, out, err = commands.run(commands.study("long_windows", "--run", f"s={tmp}/short", "--points", "0"))
    check(rc == 0 and "point 0: 8 blocks, fewer than 15: left out" in err, f"short point: exit {rc}, {err.strip()}")

raise SystemExit(check.finish())
