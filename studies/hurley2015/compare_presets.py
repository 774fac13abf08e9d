#!/usr/bin/python3
"""Error of a cheaper preset against a reference one at the points both ran.

  tools/friction studies/hurley2015/compare_presets.py results/ds1-reduced.csv results/ds1-paper.csv

For each common point (same data set and point index, i.e. the same target
I) and each quantity it prints the relative difference (cheap - reference) /
reference and, beside it, the combined standard error of that difference, so
that a bias (|difference| well above the error) is told apart from noise.
Writes the same table as markdown with --md FILE. --quantities chooses the
columns (e.g. the friction measures of docs/friction-measures.md); a column a
table lacks (one older than it) reads '-'. --grain-steps adds each point's
cost ratio in grain-steps (transient included; the load-free cost), and
--summary ends with the differences beyond 2 combined standard errors,
counted and named. The tables are read by
friction.tableio: one that is not a sweep table stops it with one line
naming the file; a row without a finite I or steady flag is left out with
a warning naming it.
"""
import argparse
import math
import os
import sys

from friction import FrictionError, tableio
from friction.sweep.cost import row_cost
from friction_measures import num
from markdown import emit

QUANTITIES = ["mu7_of_means", "mu6_of_means", "mu_wall", "phi", "Z", "mu_n", "mu_s", "gn_norm", "gs_norm", "I"]


def at_I(table, I, keys):
    """A row of the cheap table interpolated, linearly in log I between its
    two neighbouring steady points, to the measured I of a reference point
    (values and errors alike); None outside the table's range."""
    pts = sorted(((num(r, "I"), r) for r in table.values() if r["steady"] == 1 and num(r, "I") > 0),
                 key=lambda p: p[0])
    for (I0, r0), (I1, r1) in zip(pts, pts[1:]):
        if I0 <= I <= I1:
            w = math.log(I / I0) / math.log(I1 / I0) if I1 > I0 else 0.0
            out = {k: (1 - w) * num(r0, k) + w * num(r1, k) for k in keys}
            out.update(steady=1.0, I=I, wall_time=(1 - w) * num(r0, "wall_time") + w * num(r1, "wall_time"))
            return out
    return None


def rows(path):
    """{point: row} of the table's finished rows (FrictionError for a file that is not a sweep table)."""
    t = tableio.load(path, ("point", "steady"), ("point", "I", "steady"))
    tableio.require_rows(t)
    for line in t.warnings:
        print(f"compare_presets.py: warning: {line}", file=sys.stderr)
    return {int(r["point"]): r for r in t.rows()}


def plot(paths, out):
    """The tables' mu (Eq. 7), phi, Z and mu_n against the measured I, with
    block standard errors; one marker per table (labelled by its preset)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("mu7_of_means", "mu (Eq. 7)"), ("phi", "phi"), ("Z", "Z"), ("mu_n", "mu_n")]
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.8))
    for j, path in enumerate(paths):
        t = sorted(rows(path).values(), key=lambda r: r["I"])
        if not t:
            continue
        label = f"{t[0]['dataset']} {t[0]['preset']} ({t[0]['grains']:g} grains, stiffness {t[0]['stiffness']:g})"
        for ax, (q, name) in zip(axes, panels):
            ax.errorbar([r["I"] for r in t], [num(r, q) for r in t],
                        yerr=[num(r, q + "_err") for r in t], marker="osD^v"[j % 5], ms=4,
                        lw=0.8, capsize=2, label=label)
            ax.set_xscale("log")
            ax.set_xlabel("I")
            ax.set_title(name)
            ax.grid(alpha=0.3)
    axes[2].set_yscale("log")
    axes[3].set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cheap")
    ap.add_argument("reference")
    ap.add_argument("--md", default=None)
    ap.add_argument("--plot", default=None, help="PNG: mu, phi, Z, mu_n against I of every table given")
    ap.add_argument("--also", nargs="*", default=[], help="more tables to draw in --plot")
    ap.add_argument("--quantities", nargs="+", default=QUANTITIES, metavar="COLUMN",
                    help="the columns to compare (default: %(default)s)")
    ap.add_argument("--no-cost", action="store_true", help="leave out the cost column (wall times)")
    ap.add_argument("--grain-steps", action="store_true",
                    help="add a column: the points' cost ratio in grain-steps (transient included; load-free)")
    ap.add_argument("--summary", action="store_true",
                    help="end with the count of differences beyond 2 combined standard errors, per quantity")
    ap.add_argument("--at-equal-I", action="store_true",
                    help="compare at the reference point's measured I: the cheap table interpolated in log I "
                         "between its neighbouring steady points (the same target I can give a few per cent "
                         "different measured I in the two cells)")
    args = ap.parse_args(argv)
    try:
        return compare(args)
    except FrictionError as e:
        print(f"compare_presets.py: {e}", file=sys.stderr)
        return 1


def compare(args):
    if args.plot:
        plot([args.reference, args.cheap] + args.also, args.plot)
    a, b = rows(args.cheap), rows(args.reference)
    common = sorted(set(a) & set(b))
    if args.at_equal_I:
        keys = [k for q in args.quantities for k in (q, q + "_err")]
        a = {k: at_I(a, num(b[k], "I"), keys) for k in b}
        common = sorted(k for k in b if a[k] is not None)
    qs = args.quantities
    cost_head = "" if args.no_cost else " cost ratio (wall time, at each run's own machine load) |"
    head = "| point | I (ref) | " + " | ".join(qs) + " |" + cost_head
    if args.grain_steps:
        head += " cost ratio (grain-steps) |"
    lines = [head, "|" + "---|" * (len(qs) + 2 + (not args.no_cost) + args.grain_steps)]
    beyond = {q: [] for q in qs}
    for k in common:
        ra, rb = a[k], b[k]
        cells = []
        for q in qs:
            va, vb = num(ra, q), num(rb, q)
            ea, eb = num(ra, q + "_err"), num(rb, q + "_err")
            rel = va / vb - 1
            err = math.hypot(ea / vb, va * eb / vb ** 2)
            cells.append(f"{rel:+.3f} ± {err:.3f}" if math.isfinite(rel) else "-")
            if math.isfinite(rel) and err > 0 and abs(rel) > 2 * err:
                beyond[q].append(f"{k} ({rel / err:+.1f})")
        cost = "" if args.no_cost else f" {num(ra, 'wall_time') / num(rb, 'wall_time'):.3f} |"
        if args.grain_steps:
            cost += f" {row_cost(ra, args.cheap)[2] / row_cost(rb, args.reference)[2]:.3f} |"
        flag = "" if ra["steady"] == rb["steady"] == 1 else " (not steady)"
        lines.append(f"| {k}{flag} | {rb['I']:.3g} | " + " | ".join(cells) + " |" + cost)
    if args.summary:
        n = sum(len(v) for v in beyond.values())
        lines.append(f"\n{n} of {len(common) * len(qs)} differences beyond 2 combined standard errors "
                     f"(by chance ~{0.0455 * len(common) * len(qs):.1f}): "
                     + "; ".join(f"{q} at {', '.join(v)}" for q, v in beyond.items() if v) + ".")
    if args.at_equal_I:
        left = sorted(k for k in b if a[k] is None)
        if left:  # said, not dropped silently: the table would look complete
            lines.append(f"\nNot compared (I outside the steady range of {os.path.basename(args.cheap)}, which "
                         f"needs steady points on both sides): point{'s' if len(left) > 1 else ''} "
                         + ", ".join(f"{k} (I = {num(b[k], 'I'):.3g})" for k in left) + ".")
    return emit("\n".join(lines) + "\n", args.md,
                f"Relative difference ({args.cheap} - {args.reference}) / reference, ± combined standard "
                f"error (studies/hurley2015/compare_presets.py)\n\n")


if __name__ == "__main__":
    sys.exit(main())
