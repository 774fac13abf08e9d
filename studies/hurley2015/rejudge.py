#!/usr/bin/python3
"""Points of a finished sweep judged again by today's steady rule (or by
targets), segment by segment, from their stored segments alone: after how
many segments would each have finished, and with which row?

  tools/friction studies/hurley2015/rejudge.py results/sweep-state/ds1-fast --table results/ds1-fast.csv \\
      [--preset fast] [--points 21,22] [--target mu7=0.005] [--md FILE]

Issue 28 (time to a friction curve): DS1's high-I points were run to ~150
segments by `--min-tP 300`; this says how many the rule itself needs. For
each point: the first n of its segments after which rule.judge finishes it
(without --min-tP), that window's start, mu7 +- its error and the momentum
residual r_shear, against the table's row (its n_segments and mu7), the
difference in standard errors of the difference, and the grain-steps saved.
The rule at the table's own n must give the table's row (checked: a
mismatch is printed as such, the state is then not the table's; with
--keep-warm-seg0, a rule that is not the table's, it is expected).
"""
import argparse
import math
import os

from friction import FrictionError, tableio
from friction.sweep import config as cfg
from friction.sweep.rule import judge, parse_targets
from friction.sweep.schema import TABLE_COLUMNS
from friction.sweep.segments import read_segments
from markdown import emit


def first_finish(segs, pr, num):
    """(n, row) of the first n segments after which judge finishes; (None, row of all) if none does."""
    for n in range(1, len(segs) + 1):
        finished, row = judge(segs[:n], pr, num)
        if finished:
            return n, row
    return None, judge(segs, pr, num)[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("state", help="a sweep's work directory or saved state (point_KK/seg_KK.json)")
    ap.add_argument("--table", required=True, help="the sweep's table")
    ap.add_argument("--preset", default=None, help="the preset (default: the table's)")
    ap.add_argument("--points", default=None, help="comma-separated point indices (default: every one stored)")
    ap.add_argument("--target", default=None, help="judge by these target errors (sweep run --target)")
    ap.add_argument("--keep-warm-seg0", action="store_true",
                    help="what if a warm start's segment 0 at the coarse time step of preset quick (the points "
                         "whose walls are slower than sqrt(P/rho)) may be in the window, and such a point "
                         "needs one segment less (rule.judge's warm_slow_first = 0)")
    ap.add_argument("--md", default=None, help="also write the table as markdown here")
    a = ap.parse_args(argv)
    try:
        t = tableio.read(a.table, ("point", "status", "n_segments", "mu7", "mu7_err", "grains", "steps_per_segment"))
    except FrictionError as e:
        raise SystemExit(f"rejudge.py: {e}") from None
    rows = {int(r["point"]): r for r in t.rows() if r["status"] == "ok"}
    preset = a.preset or (str(t["preset"][0]) if "preset" in t and t.nrows else "")
    if preset not in cfg.PRESETS:
        raise SystemExit(f"rejudge.py: --preset {preset!r}: not one of {', '.join(cfg.PRESETS)}")
    pr, num = dict(cfg.PRESETS[preset]), cfg.scene_numbers(preset)
    if a.keep_warm_seg0:
        pr["warm_slow_first"] = 0
    if a.target:
        try:
            pr["targets"] = parse_targets(a.target, TABLE_COLUMNS)
        except ValueError as e:
            raise SystemExit(f"rejudge.py: --target: {e}") from None
    points = [int(p) for p in a.points.split(",")] if a.points else sorted(rows)
    lines = ["| point | I | table: segments, mu7 | rule: finished after | window from | mu7 | r_shear % | "
             "difference / se | grain-steps saved |", "|---|---|---|---|---|---|---|---|---|"]
    saved = total = 0.0
    for k in points:
        pdir = os.path.join(a.state, f"point_{k:02d}")
        if k not in rows or not os.path.isdir(pdir):
            lines.append(f"| {k} | - | not in the table or the state | | | | | | |")
            continue
        r = rows[k]
        try:
            segs = read_segments(pdir)[:int(r["n_segments"])]
        except Exception as e:  # noqa: BLE001 (a corrupt segment: say it, go on)
            lines.append(f"| {k} | {r['I']:.3g} | unreadable: {e} | | | | | | |")
            continue
        _, full = judge(segs, pr, num)
        same = abs(full["mu7"] - r["mu7"]) <= 1e-9 * abs(r["mu7"]) and len(segs) == int(r["n_segments"])
        n, row = first_finish(segs, pr, num)
        per_seg = r["grains"] * r["steps_per_segment"]
        total += per_seg * len(segs)
        if n is None:
            lines.append(f"| {k} | {r['I']:.3g} | {int(r['n_segments'])}, {r['mu7']:.4f} | not within "
                         f"{len(segs)}{'' if same else ' (state differs from the table)'} | | | | | 0 |")
            continue
        saved += per_seg * (len(segs) - n)
        se = math.hypot(row["mu7_err"], r["mu7_err"])
        rs = row.get("r_shear", math.nan)
        rs_err = row.get("r_shear_err", math.nan)
        lines.append(f"| {k} | {r['I']:.3g} | {int(r['n_segments'])}, {r['mu7']:.4f} +- {r['mu7_err']:.4f}"
                     f"{'' if same else ' (state differs from the table)'} | {n} | {row['window_start']} | "
                     f"{row['mu7']:.4f} +- {row['mu7_err']:.4f} | {100 * rs:+.1f} +- {100 * rs_err:.1f} | "
                     f"{(row['mu7'] - r['mu7']) / se:+.1f} | {per_seg * (len(segs) - n):.3g} |")
    text = "\n".join(lines) + (f"\n\nSaved {saved:.3g} of these points' {total:.3g} grain-steps "
                               f"({saved / total:.0%})." if total else "")
    emit(text, a.md)


if __name__ == "__main__":
    main()
