#!/usr/bin/python3
"""Error of a cheaper preset against a reference one at the points both ran.

  /usr/bin/python3 tools/compare_presets.py results/ds1-reduced.csv results/ds1-paper.csv

For each common point (same data set and point index, i.e. the same target
I) and each quantity it prints the relative difference (cheap - reference) /
reference and, beside it, the combined standard error of that difference, so
that a bias (|difference| well above the error) is told apart from noise.
Writes the same table as markdown with --md FILE.
"""
import argparse
import csv
import math

QUANTITIES = ["mu7_of_means", "mu6_of_means", "mu_wall", "phi", "Z", "mu_n", "mu_s", "gn_norm", "gs_norm", "I"]


def rows(path):
    with open(path) as f:
        return {int(r["point"]): r for r in csv.DictReader(f) if r["status"] == "ok"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cheap")
    ap.add_argument("reference")
    ap.add_argument("--md", default=None)
    args = ap.parse_args()
    a, b = rows(args.cheap), rows(args.reference)
    common = sorted(set(a) & set(b))
    head = "| point | I (ref) | " + " | ".join(QUANTITIES) + " | cost ratio (wall time) |"
    lines = [head, "|" + "---|" * (len(QUANTITIES) + 3)]
    for k in common:
        ra, rb = a[k], b[k]
        cells = []
        for q in QUANTITIES:
            va, vb = float(ra[q]), float(rb[q])
            ea, eb = float(ra.get(q + "_err") or "nan"), float(rb.get(q + "_err") or "nan")
            rel = va / vb - 1
            err = math.hypot(ea / vb, va * eb / vb ** 2)
            cells.append(f"{rel:+.3f} ± {err:.3f}")
        cost = float(ra["wall_time"]) / float(rb["wall_time"])
        flag = "" if ra["steady"] == rb["steady"] == "1" else " (not steady)"
        lines.append(f"| {k}{flag} | {float(rb['I']):.3g} | " + " | ".join(cells) + f" | {cost:.3f} |")
    text = "\n".join(lines)
    print(text)
    if args.md:
        with open(args.md, "w") as f:
            f.write(f"Relative difference ({args.cheap} - {args.reference}) / reference, ± combined standard "
                    f"error (tools/compare_presets.py)\n\n" + text + "\n")


if __name__ == "__main__":
    main()
