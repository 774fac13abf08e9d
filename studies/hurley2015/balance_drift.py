#!/usr/bin/python3
"""How a sweep point's momentum balance evolves over its run: is a residual
in the steady window a transient still relaxing, or does it stay?

  tools/friction studies/hurley2015/balance_drift.py runs/ds1-fast 22 [--preset fast] [--span 40]

From the point's segments (seg_KK.json; no restart file needed) it recovers
the blocks as the sweep does (friction.stats: decumulate, balances) and prints, for
consecutive spans of --span pressure times t_P from the start of the shear,
and for the first and second half of the sweep's steady window (point.json's
window_start), the walls' traction ratio against the bulk total-stress mu
(r_momentum) and its parts r_shear, r_normal, in percent, each with its
jackknife error over super-blocks of the preset's balance_block_tP. A
residual that falls from span to span is the relaxation of the near-wall
momentum (docs/friction-measures.md); one that stays is not.
"""
import argparse
import math
import os

from friction import sweep
from friction.sweep import config as cfg

KEYS = ("r_momentum", "r_shear", "r_normal")


def spans(blocks, block_tP, span_tP, min_block):
    """[(t0, t1, balances)] over consecutive spans of span_tP (the last one may be shorter)."""
    per = max(1, int(round(span_tP / block_tP)))
    out = []
    for i in range(0, len(blocks), per):
        part = blocks[i:i + per]
        if len(part) >= 2:
            out.append((i * block_tP, (i + len(part)) * block_tP, sweep.window_balances(part, min_block)))
    return out


def fmt(b):
    return " | ".join(f"{100 * b[k]:+.2f} ± {100 * b[k + '_err']:.2f}" if math.isfinite(b.get(k + "_err", math.nan))
                      else (f"{100 * b[k]:+.2f}" if k in b else "-") for k in KEYS)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("work", help="a sweep's work directory (runs/<dataset>-<preset>)")
    ap.add_argument("point", type=int)
    ap.add_argument("--preset", default=None, help="the preset (default: from the work directory's name)")
    ap.add_argument("--span", type=float, default=40.0, help="pressure times per line (default 40)")
    a = ap.parse_args(argv)
    parts = os.path.basename(os.path.normpath(a.work)).split("-")
    preset = a.preset or (parts[1] if len(parts) > 1 else "")
    if not preset:
        raise SystemExit(f"balance_drift.py: {a.work}: its name does not say the preset (<dataset>-<preset>): "
                         "give --preset")
    if preset not in cfg.PRESETS:
        raise SystemExit(f"balance_drift.py: --preset {preset}: not one of {', '.join(cfg.PRESETS)}")
    if not a.span > 0:
        raise SystemExit(f"balance_drift.py: --span {a.span:g}: give a positive number of pressure times")
    pdir = os.path.join(a.work, f"point_{a.point:02d}")
    try:
        segs = sweep.read_segments(pdir)
        row = sweep.read_json(os.path.join(pdir, "point.json")) if os.path.exists(os.path.join(pdir, "point.json")) \
            else None
    except sweep.BadFile as e:
        raise SystemExit(f"balance_drift.py: {e}") from None
    if len(segs) < 3:
        raise SystemExit(f"balance_drift.py: {pdir} has {len(segs)} segments: nothing to follow")
    num = cfg.scene_numbers(preset)
    blocks = sweep.decumulate(segs)
    sweep.balances(blocks)
    if "wall_shear" not in blocks[-1]:
        raise SystemExit(f"balance_drift.py: {pdir}: its segments predate the balance columns")
    block_tP = segs[-1]["steps"] * segs[-1].get("dt", num["dt"]) / num["tP"]  # (its own dt: preset quick)
    min_block = math.ceil(cfg.PRESETS[preset].get("balance_block_tP", 0) / block_tP)
    start, note = None, ""
    if row is not None:
        start = row.get("window_start")
        if int(row.get("n_segments", 0) or 0) > len(segs):
            note = (f" (its row counts {row['n_segments']} segments: the later ones are lost here, so the window "
                    "lines below are not the table's)")
    print(f"{pdir}: {len(segs)} segments of {block_tP:.3g} t_P{note}; errors over super-blocks of {min_block} "
          f"segments\n\n| t/t_P from the start | r_momentum % | r_shear % | r_normal % |\n|---|---|---|---|")
    for t0, t1, b in spans(blocks[1:], block_tP, a.span, min_block):  # segment 0 starts from rest
        print(f"| {t0 + block_tP:.0f} .. {t1 + block_tP:.0f} | {fmt(b)} |")
    if start is not None:
        w = blocks[start:]
        half = len(w) // 2
        for name, part, t0 in (("window, first half", w[:half], start), ("window, second half", w[half:],
                                                                          start + half)):
            if len(part) >= 2:
                b = sweep.window_balances(part, min_block)
                print(f"| {name}: {t0 * block_tP:.0f} .. {(t0 + len(part)) * block_tP:.0f} | {fmt(b)} |")
        print(f"| window{'' if note else ' (the table' + chr(39) + 's row)'}: {start * block_tP:.0f} .. {len(blocks) * block_tP:.0f} | "
              f"{fmt(sweep.window_balances(w, min_block))} |")


if __name__ == "__main__":
    main()
