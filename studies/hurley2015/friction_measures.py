#!/usr/bin/python3
"""The friction measures of a sweep table side by side, and the measured terms
that separate them (docs/friction-measures.md is built on this table).

  tools/friction studies/hurley2015/friction_measures.py results/ds1-fast.csv [--md out.md]

Per point (measured I, steady flag):
  measures   mu7 (Eq. 7, contact stress of the slab, ratio of window means),
             mu_total (contact + kinetic stress of the slab), mu6 (Eq. 6 with
             the contact sigma_yy), mu6_total (Eq. 6 with the total sigma_yy),
             mu_wall (the walls' mean shear over their mean normal stress)
  terms      kinetic    mu_total - mu7: the streaming stress
             slab       mu7 - mu7_layer: the inner slab against the whole layer
             ratios     mean of per-sample ratios - ratio of means (Eq. 7)
             slip       1 - gammadot_profile / gammadot_walls: the walls' shear
                        rate against the grains' (Eq. 6 uses the walls')
             walls      top - bottom: mu_wall_top - mu_wall_bottom, and
                        (sigma_top - sigma_bottom) / P
             slosh      rms piston velocity / sqrt(P/rho), gap spread / d
  balances   r_energy, r_momentum (= its parts r_shear and r_normal), r_eq6,
             in percent, with their standard errors
Rows without the balance columns (tables older than the kinetic stress) show '-'.

--targets prints instead the three targets of issue 12 over the table's
steady points, each with the point where it comes closest to its limit and
every point that misses it:
  energy closure  |r_energy| <= 1 % of the wall work
  momentum        |r_momentum| (walls' traction ratio against the bulk
                  total-stress mu) <= 2 % or <= 2 standard errors
  Eq. 6           |r_eq6| (Eq. 6 with the total sigma_yy against the
                  total-stress mu) <= 2 % or <= 2 standard errors
A target that allows 2 standard errors judges a point only where its
standard error is at most half the limit (so 2 errors never exceed it): a
noisier point is "undetermined", named with its error, neither met nor missed.

The table is read by friction.tableio: a file that is not a sweep table
stops it with one line naming the file; a row without a finite I or steady
flag is left out with a warning naming it.
"""
import argparse
import math
import os
import sys

from friction import FrictionError, tableio
from friction.scene import D_VOL, SCENE
from friction.stats import pm
from markdown import emit


def num(row, key):
    """A row's value of key as a float; NaN when the row lacks it or it is text."""
    v = row.get(key)
    try:
        return float(v) if v is not None and v != "" else float("nan")
    except ValueError:
        return float("nan")


def fmt(v, spec=".3f"):
    return "-" if not math.isfinite(v) else format(v, spec)


def percent(row, key, scale=100.0, digits=1):
    """'+v ± e' of key and key_err scaled (per cent by default); '-' without a value."""
    v, e = num(row, key), num(row, key + "_err")
    if not math.isfinite(v):
        return "-"
    return pm(v * scale, e * scale, f"+.{digits}f", f".{digits}f")


def table(rows):
    vref = math.sqrt(SCENE["P"] / SCENE["rho"])
    d = D_VOL
    head = ("| I | steady | mu7 | mu_total | mu6 | mu6_total | mu_wall | kinetic | slab | ratios | slip % | "
            "walls top-bottom: mu, sigma/P | slosh: v_rms/v_P, gap sd/d | r_energy % | r_momentum % | r_shear % | "
            "r_normal % | "
            "r_eq6 % |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in sorted(rows, key=lambda r: num(r, "I")):
        mu7 = num(r, "mu7_window")
        if not math.isfinite(mu7):
            mu7 = num(r, "mu7_of_means")
        mut = num(r, "mu_total_window")
        if not math.isfinite(mut):
            mut = num(r, "mu_total_of_means")
        mu6 = num(r, "mu6_of_means")
        mu6t = num(r, "mu6_total_window")
        muw = num(r, "mu_wall_of_means")
        if not math.isfinite(muw):
            muw = num(r, "mu_wall")
        slip = 1 - num(r, "gammadot_profile") / num(r, "gammadot") if num(r, "gammadot") else float("nan")
        walls = f"{fmt(num(r, 'mu_wall_top') - num(r, 'mu_wall_bottom'), '+.3f')}, " \
                f"{fmt(num(r, 'sigma_top_over_P') - num(r, 'sigma_bottom_over_P'), '+.3f')}"
        slosh = f"{fmt(num(r, 'piston_vy_rms') / vref, '.3f')}, {fmt(num(r, 'gap_std') / d, '.3f')}"
        out.append("| " + " | ".join([
            fmt(num(r, "I"), ".4f"), f"{num(r, 'steady'):g}", fmt(mu7), fmt(mut), fmt(mu6), fmt(mu6t), fmt(muw),
            fmt(mut - mu7, "+.3f"), fmt(mu7 - num(r, "mu7_layer_of_means"), "+.3f"),
            fmt(num(r, "mu7") - num(r, "mu7_of_means"), "+.4f"), fmt(100 * slip, "+.1f"), walls, slosh,
            *(percent(r, k) for k in ("r_energy", "r_momentum", "r_shear", "r_normal", "r_eq6"))]) + " |")
    return "\n".join(out) + "\n"


# issue 12's targets: (column, relative limit, or within this many standard errors)
TARGETS = (("r_energy", "energy closure", 0.01, None), ("r_momentum", "momentum balance", 0.02, 2.0),
           ("r_eq6", "Eq. 6 against the total-stress mu", 0.02, 2.0))


def allowance(e, limit, nsig):
    """The largest |residual| a target accepts: the limit, or nsig errors where larger."""
    return max(limit, nsig * e) if nsig is not None and math.isfinite(e) else limit


def determined(e, limit, nsig):
    """A target with an allowance of nsig errors judges a point only if its error is at most half the limit."""
    return nsig is None or (math.isfinite(e) and e <= limit / 2)


def meets(v, e, limit, nsig):
    return determined(e, limit, nsig) and abs(v) <= allowance(e, limit, nsig)


def targets(rows):
    """Markdown lines: per target, how many steady points meet it, the
    point nearest its limit and every miss (with the value and its error)."""
    steady = sorted((r for r in rows if num(r, "steady") == 1), key=lambda r: num(r, "I"))
    if not steady:
        return "No steady points.\n"
    I = [num(r, "I") for r in steady]
    out = [f"{len(steady)} steady points of {len(rows)}, I = {min(I):.2g} .. {max(I):.2g}:\n"]
    for key, name, limit, nsig in TARGETS:
        have = [r for r in steady if math.isfinite(num(r, key))]
        if not have:
            out.append(f"- {name}: not measured (the table predates the balance columns)")
            continue
        rule = f"|{key}| <= {limit:.0%}" + (f" or {nsig:g} standard errors, each at most {limit / 2:.0%}" if nsig else "")
        open_ = [r for r in have if not determined(num(r, key + "_err"), limit, nsig)]
        judged = [r for r in have if r not in open_]
        miss = [r for r in judged if not meets(num(r, key), num(r, key + "_err"), limit, nsig)]
        text = f"- {name} ({rule}): met at {len(judged) - len(miss)} of {len(have)} points"
        if judged:
            worst = max(judged, key=lambda r: abs(num(r, key)) / allowance(num(r, key + "_err"), limit, nsig))
            text += f"; nearest its limit {percent(worst, key, digits=2)} % at I = {num(worst, 'I'):.2g}"
        if open_:
            text += ("; undetermined (standard error above half the limit) at " +
                     ", ".join(f"I = {num(r, 'I'):.2g} ({percent(r, key, digits=2)} %)" for r in open_))
        if miss:
            text += "; **missed** at " + ", ".join(f"I = {num(r, 'I'):.2g} ({percent(r, key, digits=2)} %)" for r in miss)
        out.append(text)
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("--md", default=None, help="write the table to this file too")
    ap.add_argument("--targets", action="store_true", help="print the issue 12 targets over the points instead")
    a = ap.parse_args(argv)
    try:
        t = tableio.load(a.table, ("steady",), ("I", "steady"))
        tableio.require_rows(t)
    except FrictionError as e:
        print(f"friction_measures.py: {e}", file=sys.stderr)
        return 1
    for line in t.warnings:
        print(f"friction_measures.py: warning: {line}", file=sys.stderr)
    rows = t.rows()
    text = f"From `{os.path.relpath(a.table)}` ({len(rows)} points):\n\n" + (targets(rows) if a.targets else table(rows))
    return emit(text, a.md)


if __name__ == "__main__":
    sys.exit(main())
