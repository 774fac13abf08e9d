#!/usr/bin/python3
"""Are a sweep table's standard errors right? Each quantity's values are
fitted, weighted by 1/err^2, with a polynomial of degree --deg in log I over
each I range (--split gives the boundaries), and the reduced chi-squared of
the residuals is printed: about 1 when the quoted errors are the points'
real scatter (independent points on a smooth curve), k^2 when they are k
times too small. A curve that is not smooth at that degree inflates it too,
so read it against the other quantities of the same table.

  tools/friction studies/hurley2015/error_check.py results/ds1-fast.csv --quantities phi mu7 Z --split 0.06

Output: a markdown table (table, quantity, I range, points, chi2/dof and the
factor sqrt(chi2/dof) by which the errors would have to grow). The table is
read by friction.tableio (a file that is not a sweep table: one line naming
it); a range with fewer than deg + 3 points is left out, said."""
import argparse
import math
import sys

import numpy as np

from friction import FrictionError, tableio


def reduced_chi2(logI, y, err, deg):
    """chi2 / (n - deg - 1) of y around its weighted polynomial fit of degree deg in logI."""
    c = np.polyfit(logI, y, deg, w=1.0 / err)
    res = (y - np.polyval(c, logI)) / err
    return float(np.sum(res ** 2) / (len(y) - deg - 1))


def check(path, quantities, split, deg):
    keys = [k for q in quantities for k in (q, q + "_err")]
    t = tableio.load(path, tuple(keys), tuple(keys))
    tableio.require_rows(t)
    for line in t.warnings:
        print(f"error_check.py: warning: {line}", file=sys.stderr)
    edges = [0.0] + sorted(split) + [math.inf]
    lines = []
    for q in quantities:
        for lo, hi in zip(edges[:-1], edges[1:]):
            m = (t["I"] >= lo) & (t["I"] < hi) & (t[q + "_err"] > 0)
            n = int(m.sum())
            where = f"{lo:g} .. {hi:g}" if math.isfinite(hi) else f">= {lo:g}"
            if n < deg + 3:
                print(f"error_check.py: {path}: {q} at I {where}: {n} points, fewer than deg + 3 = {deg + 3}: "
                      "left out", file=sys.stderr)
                continue
            r = reduced_chi2(np.log(t["I"][m]), t[q][m], t[q + "_err"][m], deg)
            lines.append(f"| {path} | {q} | {where} | {n} | {r:.2f} | {math.sqrt(r):.2f} |")
    return lines


HEAD = ["| table | quantity | I range | points | chi2/dof | errors x |", "|---|---|---|---|---|---|"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tables", nargs="+")
    ap.add_argument("--quantities", nargs="+", default=["phi", "mu7", "Z"], metavar="COLUMN")
    ap.add_argument("--split", nargs="*", type=float, default=[], help="I boundaries between the fitted ranges")
    ap.add_argument("--deg", type=int, default=3, help="polynomial degree in log I (default 3)")
    a = ap.parse_args(argv)
    if a.deg < 0:
        print("error_check.py: --deg must be >= 0", file=sys.stderr)
        return 1
    try:
        lines = [line for path in a.tables for line in check(path, a.quantities, a.split, a.deg)]
        sys.stdout.write("\n".join(HEAD + lines) + "\n")
    except FrictionError as e:
        print(f"error_check.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
