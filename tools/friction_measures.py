#!/usr/bin/python3
"""The friction measures of a sweep table side by side, and the measured terms
that separate them (docs/friction-measures.md is built on this table).

  /usr/bin/python3 tools/friction_measures.py results/ds1-fast.csv [--md out.md]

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
  balances   r_energy, r_shear, r_normal, r_eq6 with their standard errors
Rows without the balance columns (tables older than the kinetic stress) show '-'.
"""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep_config as cfg  # noqa: E402


def num(row, key):
    try:
        v = float(row.get(key, ""))
    except ValueError:
        return float("nan")
    return v


def fmt(v, spec=".3f"):
    return "-" if not math.isfinite(v) else format(v, spec)


def pm(row, key, scale=100.0):
    v, e = num(row, key), num(row, key + "_err")
    if not math.isfinite(v):
        return "-"
    return f"{v * scale:+.1f} ± {e * scale:.1f}" if math.isfinite(e) else f"{v * scale:+.1f}"


def table(rows):
    vref = math.sqrt(cfg.SCENE["P"] / cfg.SCENE["rho"])
    d = cfg.SCENE["d"] * ((0.8 ** 3 + 1.2 ** 3) / 2) ** (1 / 3)
    head = ("| I | steady | mu7 | mu_total | mu6 | mu6_total | mu_wall | kinetic | slab | ratios | slip % | "
            "walls top-bottom: mu, sigma/P | slosh: v_rms/v_P, gap sd/d | r_energy % | r_shear % | r_normal % | "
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
            fmt(num(r, "I"), ".4f"), str(r.get("steady", "")), fmt(mu7), fmt(mut), fmt(mu6), fmt(mu6t), fmt(muw),
            fmt(mut - mu7, "+.3f"), fmt(mu7 - num(r, "mu7_layer_of_means"), "+.3f"),
            fmt(num(r, "mu7") - num(r, "mu7_of_means"), "+.4f"), fmt(100 * slip, "+.1f"), walls, slosh,
            pm(r, "r_energy"), pm(r, "r_shear"), pm(r, "r_normal"), pm(r, "r_eq6")]) + " |")
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("--md", default=None, help="write the table to this file too")
    a = ap.parse_args(argv)
    with open(a.table) as f:
        rows = [r for r in csv.DictReader(f) if r.get("status") == "ok"]
    text = f"From `{os.path.relpath(a.table)}` ({len(rows)} points):\n\n" + table(rows)
    sys.stdout.write(text)
    if a.md:
        with open(a.md, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
