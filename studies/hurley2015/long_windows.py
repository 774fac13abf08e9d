#!/usr/bin/python3
"""Do the short steady windows of a sweep carry a start-dependent bias, and
are their standard errors honest? Points continued far beyond where the rule
finished them (sweep run --points K --min-tP T --max-segments N on a copy of
the work directory) answer both from their own blocks:

  tools/friction studies/hurley2015/long_windows.py --run warm=runs/ext/ds1-quick-lammps \\
      --run cold=runs/ext/ds1-fast-lammps --points 9-19 [--early 5] [--late-from 10] [--md FILE]

For each quantity (--quantities) and each run:
- **early against late:** the mean of blocks 1..early (the window the rule
  takes at mid I, segment 0 dropped) minus the mean of blocks late_from..end,
  in per cent of the late mean, with its standard error (blocks treated as
  independent, which the next item checks). Pooled over the points, a
  difference several standard errors from 0 is a transient the short window
  keeps: its sign says which way the start relaxes.
- **statistical inefficiency** s(m): the variance of means of m consecutive
  blocks times m over the variance of single blocks, over blocks 1..end,
  each point's blocks relative to their mean, pooled over the points as a
  ratio of the sums (a mean of per-point ratios of ~30 blocks reads 5-10 %
  low for correlated blocks), with a jackknife standard error over the
  points. s = 1 for independent blocks; a window's standard error from its
  block scatter is sqrt(s) times too small otherwise.
- **run against run:** the late means of two runs of the same point (the
  first two --run), their difference in per cent and in combined standard
  errors (late blocks' scatter, times sqrt(s(5)) of that quantity), pooled.

A point with fewer than late_from + 5 blocks is left out, said. Blocks are
those of the sweep (friction.stats.decumulate of the point's segments)."""
import argparse
import math
import os
import sys

import numpy as np

from friction import FrictionError
from friction.stats import decumulate
from friction.sweep.segments import read_segments
from markdown import emit

BATCHES = (2, 3, 5)


def parse_points(text):
    """'9-19' or '9,10,12' -> sorted point indices."""
    out = set()
    for part in text.split(","):
        lo, sep, hi = part.partition("-")
        try:
            out.update(range(int(lo), int(hi) + 1) if sep else [int(lo)])
        except ValueError:
            raise SystemExit(f"long_windows.py: --points {text!r}: give indices such as 9-19 or 9,10,12") from None
    return sorted(out)


def inefficiency_parts(y, m):
    """(m var(means of m consecutive blocks), var(blocks)) of y relative to its mean, over the last
    len(y) // m * m blocks (None with fewer than 3 such means)."""
    nb = len(y) // m
    if nb < 3:
        return None
    y = y[len(y) - nb * m:] / abs(np.mean(y))
    return float(y.reshape(nb, m).mean(axis=1).var(ddof=1) * m), float(y.var(ddof=1))


def pooled_ratio(parts):
    """sum of numerators / sum of denominators over the points, and its jackknife standard error
    over the points: (nan, nan) without parts."""
    p = np.array([x for x in parts if x is not None])
    if len(p) < 2:
        return math.nan, math.nan
    num, den = p[:, 0].sum(), p[:, 1].sum()
    jack = (num - p[:, 0]) / (den - p[:, 1])
    return num / den, math.sqrt((len(p) - 1) * float(np.mean((jack - jack.mean()) ** 2)))


def series(work, point, key):
    """The point's block series of key (segment 0 included), or None when the point is not there."""
    pdir = os.path.join(work, f"point_{point:02d}")
    if not os.path.isdir(pdir):
        return None
    return np.array([b[key] for b in decumulate(read_segments(pdir))], float)


def pooled(values):
    v = np.array([x for x in values if math.isfinite(x)])
    if len(v) == 0:
        return "-"
    return f"{v.mean():+.3f} ± {v.std(ddof=1) / math.sqrt(len(v)):.3f}" if len(v) > 1 else f"{v[0]:+.3f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", action="append", required=True, metavar="LABEL=DIR",
                    help="a work directory (or saved state) whose points were continued; give two to compare")
    ap.add_argument("--points", required=True, help="point indices, e.g. 9-19")
    ap.add_argument("--quantities", nargs="+", default=["phi", "mu7", "Z", "gn_norm", "gs_norm"])
    ap.add_argument("--early", type=int, default=5, help="blocks 1..EARLY: the short window (default 5)")
    ap.add_argument("--late-from", type=int, default=10, help="first block of the late mean (default 10)")
    ap.add_argument("--md", default=None, help="also write the tables as markdown here")
    a = ap.parse_args(argv)
    runs = []
    for r in a.run:
        label, sep, work = r.partition("=")
        if not sep or not label or not os.path.isdir(work):
            raise SystemExit(f"long_windows.py: --run {r!r}: give LABEL=DIR with an existing directory")
        runs.append((label, work))
    if a.early < 2 or a.late_from <= a.early:
        raise SystemExit("long_windows.py: need 2 <= --early < --late-from")
    points = parse_points(a.points)
    need = a.late_from + 5

    early = {(lab, q): [] for lab, _ in runs for q in a.quantities}   # per cent of the late mean, and its se
    ineff = {(lab, q, m): [] for lab, _ in runs for q in a.quantities for m in BATCHES}
    late = {}  # (label, q, point) -> (mean, se of the block scatter)
    used = {lab: [] for lab, _ in runs}
    try:
        for lab, work in runs:
            for k in points:
                ys = {q: series(work, k, q) for q in a.quantities}
                n = len(next(iter(ys.values()))) if ys[a.quantities[0]] is not None else 0
                if n < need:
                    print(f"long_windows.py: {lab} point {k}: {n} blocks, fewer than {need}: left out",
                          file=sys.stderr)
                    continue
                used[lab].append(k)
                for q, y in ys.items():
                    e, lt = y[1:a.early + 1], y[a.late_from:]
                    ref = abs(lt.mean()) or 1.0
                    diff = 100 * (e.mean() - lt.mean()) / ref
                    se = 100 * math.sqrt(e.var(ddof=1) / len(e) + lt.var(ddof=1) / len(lt)) / ref
                    early[(lab, q)].append((diff, se))
                    for m in BATCHES:
                        ineff[(lab, q, m)].append(inefficiency_parts(y[1:], m))
                    late[(lab, q, k)] = (lt.mean(), lt.std(ddof=1) / math.sqrt(len(lt)))
    except FrictionError as e:
        raise SystemExit(f"long_windows.py: {e}") from None

    out = [f"Points {', '.join(map(str, points))}; early window blocks 1..{a.early}, late mean from block "
           f"{a.late_from} (segment 0 is block 0).", "",
           "| run | points | quantity | early - late, % (pooled mean ± se) | points beyond 2 se (+/-) | "
           + " | ".join(f"s({m})" for m in BATCHES) + " |",
           "|---|---|---|---|---|" + "---|" * len(BATCHES)]
    for lab, _ in runs:
        for q in a.quantities:
            d = early[(lab, q)]
            plus = sum(1 for x, s in d if x > 2 * s)
            minus = sum(1 for x, s in d if x < -2 * s)
            cells = []
            for m in BATCHES:
                v, e = pooled_ratio(ineff[(lab, q, m)])
                cells.append(f"{v:.3f} ± {e:.3f}" if math.isfinite(v) else "-")
            out.append(f"| {lab} | {len(used[lab])} | {q} | {pooled([x for x, _ in d])} | {plus}/{minus} | "
                       + " | ".join(cells) + " |")
    if len(runs) >= 2:
        (la, _), (lb, _) = runs[:2]
        common = [k for k in used[la] if k in used[lb]]
        out += ["", f"Late means, {la} - {lb}, at the points both ran far ({', '.join(map(str, common))}); the "
                "combined error is the blocks' scatter times sqrt(s(5)) of each run:", "",
                "| quantity | mean difference, % (± se over points) | mean difference / combined se | "
                "points beyond 2 se (+/-) |", "|---|---|---|---|"]
        for q in a.quantities:
            s5 = {lab: pooled_ratio(ineff[(lab, q, 5)])[0] for lab in (la, lb)}
            pct, z = [], []
            for k in common:
                (ma, ea), (mb, eb) = late[(la, q, k)], late[(lb, q, k)]
                pct.append(100 * (ma - mb) / abs(mb))
                z.append((ma - mb) / math.sqrt(ea ** 2 * max(1.0, s5[la]) + eb ** 2 * max(1.0, s5[lb])))
            out.append(f"| {q} | {pooled(pct)} | {pooled(z)} | {sum(1 for x in z if x > 2)}/"
                       f"{sum(1 for x in z if x < -2)} |")
    return emit("\n".join(out) + "\n", a.md)


if __name__ == "__main__":
    raise SystemExit(main())
