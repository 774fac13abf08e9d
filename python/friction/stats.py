"""The statistics of the sweeps and of the tools that read their tables.

Blocks: decumulate() recovers one block average per segment from the
compute's cumulative values; average() is the mean of the steady window's
blocks with standard errors from their scatter; drift_ok() and
steady_window() choose the window (the rule of docs/sweeps.md); balances()
and window_balances() are the energy and momentum balances over it.
Tables: steady() takes the steady points' columns, pm() prints a value with
its error.
"""
import math

import numpy as np

from . import columns
from .scene import SCENE

# Quantities whose block series decide the steady window (MSER on each).
# mu_wall (wall force ratio) is left out: a few dozen wall contacts make its
# block means 5-10 times noisier than the volume-averaged mu7.
STEADY_KEYS = ("mu7", "phi", "Z")
# ... and, where the momentum rule applies (preset momentum_tol) and the blocks
# have it, the walls' shear stress over the bulk's total shear stress: at high I
# it relaxes to 1 over ~100-200 t_P while mu7, phi and Z no longer drift
# measurably (docs/friction-measures.md); its drift keeps those blocks out.
BALANCE_STEADY_KEY = "shear_balance"


def steady(d, *keys):
    """The columns `keys` of table d (column -> array) at its steady points
    (steady == 1); empty arrays for a table without rows."""
    if "steady" not in d:
        return [np.array([]) for _ in keys]
    s = d["steady"] == 1
    return [d[k][s] for k in keys]


def pm(v, e, spec=".3f", err_spec=None):
    """'v ± e' in the format spec (err_spec for the error, default spec);
    'v' alone where e is not finite."""
    return f"{v:{spec}} ± {e:{err_spec or spec}}" if math.isfinite(e) else f"{v:{spec}}"


def drift_ok(y, rel_tol):
    """True when the block series y shows no drift: the change across it from
    a least-squares line, |slope| len(y), is below both the noise bound (twice
    its standard error) or the practical bound rel_tol |mean| (whichever is
    larger), so a trend that is real but negligible does not block a point."""
    y = np.asarray(y, float)
    nb = len(y)
    i = np.arange(nb, dtype=float)
    slope, icpt = np.polyfit(i, y, 1)
    change = abs(slope) * nb
    bound = rel_tol * abs(float(np.mean(y)))
    if nb > 2:
        res = y - (icpt + slope * i)
        se_slope = math.sqrt(float(np.sum(res ** 2)) / (nb - 2) / float(np.sum((i - i.mean()) ** 2)))
        bound = max(bound, 2.0 * se_slope * nb)
    return change <= bound


def steady_window(blocks, keys, min_left=4, rel_tol=0.02, first=1):
    """(start, accepted): the steady window is blocks[start:].

    Rule (stated in docs/sweeps.md): segment 0 starts from rest (or, warm,
    from a neighbour's state the walls still adjust from) and is dropped:
    first = 1, the earliest block the window may start at. The window starts
    at the earliest block s >= first such that the
    blocks s..n-1 (at least min_left of them) show no drift (drift_ok) in any
    of `keys`; if there is none, the point is not steady yet (the window is the
    last half, reported with steady = 0).
    """
    n = len(blocks)
    for s in range(first, n - min_left + 1):
        if all(drift_ok([b[k] for b in blocks[s:]], rel_tol) for k in keys):
            return s, True
    return max(first, n // 2) if n > 1 else 0, False



def decumulate(segs):
    """The blocks of a point from its segments' printed values.

    compute dissipation keeps its running statistics in restart files (a
    compute with the same ID continues them, docs/compute-dissipation.md), and every segment
    continues from the previous segment's restart with the compute `diss`:
    the values segment n prints are means over the samples of segments
    0..n, not of segment n alone. (`samples` counts them; test_sweep checks
    that it grows by one segment's samples each time.) Each block is
    recovered exactly from two consecutive cumulative values and their sample
    counts: sample means and sums of squares are additive; the ratios of
    means (mu7_of_means, mu6_of_means) are formed again from the block's own
    means, with |gammadot| V per sample recovered from the cumulative
    mu6_of_means. corr_lhs, corr_rhs stay cumulative (their per-sample
    partners are not printed). Keys the sweep adds per segment (wall
    columns, steps, strain, wall_time) are per segment already.
    Each block also gets the balances of balances()."""
    blocks = []
    prev = None
    for s in segs:
        b = dict(s)
        n = float(s["samples"])
        n0 = float(prev["samples"]) if prev is not None else 0.0
        nb = n - n0
        if prev is not None and nb > 0:
            def split(mean_key, std_key=None):
                mean = (n * s[mean_key] - n0 * prev[mean_key]) / nb
                b[mean_key] = mean
                if std_key:  # sums of squares: (count - 1) sd^2 + count mean^2
                    ss = ((n - 1) * s[std_key] ** 2 + n * s[mean_key] ** 2
                          - (n0 - 1) * prev[std_key] ** 2 - n0 * prev[mean_key] ** 2)
                    b[std_key] = math.sqrt(max(0.0, (ss - nb * mean ** 2) / (nb - 1))) if nb > 1 else 0.0

            for m in columns.DISS_MEANS:
                if m in s and m in prev:  # segments of an older build lack the newer columns
                    split(m, m + "_std")
            split("detached_fraction")

            def gdot_v(x):  # mean |gammadot| V per sample, from mu6_of_means = work / (sigma_yy gdot_v)
                den = x["mu6_of_means"] * x["sigma_yy"]
                return columns.contact_work_rate(x) / den if den else 0.0

            gv = (n * gdot_v(s) - n0 * gdot_v(prev)) / nb
            work = columns.contact_work_rate(b)
            b["mu6_of_means"] = work / (b["sigma_yy"] * gv) if b["sigma_yy"] * gv > 0 else 0.0
            b["mu7_of_means"] = b["sigma_yx"] / b["sigma_yy"] if b["sigma_yy"] > 0 else 0.0
            if "sigma_yy_total" in b:
                syy = b["sigma_yy_total"]
                b["mu6_total_of_means"] = work / (syy * gv) if syy * gv > 0 else 0.0
                b["mu_total_of_means"] = b["sigma_yx_total"] / syy if syy > 0 else 0.0
                b["mu7_layer_of_means"] = b["sigma_yx_layer"] / b["sigma_yy_layer"] if b["sigma_yy_layer"] > 0 else 0.0
            b["samples"] = nb
        blocks.append(b)
        prev = s
    balances(blocks)
    return blocks



# The balances of a point (docs/sweeps.md, docs/friction-measures.md), over
# the steady window's blocks, as ratios of window means (a block's ratio is
# noisy where its denominator is: the walls' normal stress of a sloshing grain
# gas), each with a jackknife standard error over the blocks:
#   energy    r_energy = (W - D - dKE - dU) / W: wall work W = wall power x
#             duration (fix pressure/wall, every step) against the sampled contact
#             work D = (diss + stick_power + roll_spring_power) x duration
#             (columns.contact_work_rate) and the change of the
#             group's kinetic and elastic energy from the last sample before the
#             window to its last sample
#   momentum  r_momentum = mu_wall_of_means / mu_total_window - 1: the walls'
#             traction ratio (mean shear over the mean normal stress of both
#             walls) against the bulk (slab) total-stress ratio of means; and its
#             two parts r_shear (wall shear against the total shear stress) and
#             r_normal (walls' normal stress against the total sigma_yy)
#   Eq. 6     r_eq6 = mu6_total_window / mu_total_window - 1: the energy
#             balance's friction with the total sigma_yy against the total-stress mu
BALANCES = ["r_energy", "r_momentum", "r_shear", "r_normal", "r_eq6", "mu_wall_of_means", "mu_total_window",
            "mu6_total_window", "mu7_window"]
BALANCE_INPUTS = ("sigma_yy_total", "sigma_yx_total", "mu6_total_of_means", "wall_power", "diss", "stick_power",
                  "last_kinetic", "last_elastic", "steps", "dt", "sigma_top_over_P", "sigma_bottom_over_P",
                  "mu_wall", "sigma_yy", "sigma_yx")


def balances(blocks):
    """Per block, the additive pieces of the window balances (tables of older
    versions lack their inputs: then nothing)."""
    prev = None
    P = SCENE["P"]
    for b in blocks:
        if any(k not in b for k in BALANCE_INPUTS):
            return
        duration = b["steps"] * b["dt"]
        b["wall_work"] = b["wall_power"] * duration
        b["contact_rate"] = columns.contact_work_rate(b)
        b["contact_work"] = b["contact_rate"] * duration
        nan = float("nan")
        b["d_kinetic"] = b["last_kinetic"] - prev["last_kinetic"] if prev is not None else nan
        b["d_elastic"] = b["last_elastic"] - prev["last_elastic"] if prev is not None else nan
        b["wall_sigma"] = 0.5 * (b["sigma_top_over_P"] + b["sigma_bottom_over_P"]) * P  # both walls' mean
        b["wall_shear"] = b["mu_wall"] * b["sigma_top_over_P"] * P  # the fix's mean shear stress
        b[BALANCE_STEADY_KEY] = b["wall_shear"] / b["sigma_yx_total"] if b["sigma_yx_total"] else nan
        syy = b["sigma_yy_total"]
        b["gdot_v"] = b["contact_rate"] / (b["mu6_total_of_means"] * syy) \
            if b["mu6_total_of_means"] * syy else nan
        prev = b


def _window_values(m):
    """The window balances from (block-averaged) means m."""
    nan = float("nan")
    div = (lambda a, c: a / c if c else nan)
    w = m["wall_work"]
    mu_wall = div(m["wall_shear"], m["wall_sigma"])
    mu_tot = div(m["sigma_yx_total"], m["sigma_yy_total"])
    mu6 = div(columns.contact_work_rate(m), m["sigma_yy_total"] * m["gdot_v"])
    return dict(r_energy=div(w - m["contact_work"] - m["d_kinetic"] - m["d_elastic"], w),
                r_momentum=div(mu_wall, mu_tot) - 1, r_shear=div(m["wall_shear"], m["sigma_yx_total"]) - 1,
                r_normal=div(m["wall_sigma"], m["sigma_yy_total"]) - 1, r_eq6=div(mu6, mu_tot) - 1,
                mu_wall_of_means=mu_wall, mu_total_window=mu_tot, mu6_total_window=mu6,
                mu7_window=div(m["sigma_yx"], m["sigma_yy"]))


def window_balances(blocks, min_block=1):
    """BALANCES over the blocks (equal durations: a plain mean is the time mean), each
    with a jackknife standard error `_err` over super-blocks of `min_block`
    consecutive blocks (at high I the walls' stresses stay correlated over
    ~10 t_P, longer than a block: smaller super-blocks would understate the
    error); {} without inputs."""
    keys = ("wall_work", "contact_work", "d_kinetic", "d_elastic", "wall_shear", "wall_sigma", "sigma_yx_total",
            "sigma_yy_total", "diss", "stick_power", "gdot_v", "sigma_yx", "sigma_yy")
    if not blocks or any(k not in b for b in blocks for k in keys):
        return {}
    if all("roll_spring_power" in b for b in blocks):  # (blocks of builds before rolling resistance: 0)
        keys += ("roll_spring_power",)
    g = max(1, int(min_block))
    if len(blocks) // g >= 3:  # super-blocks (a few trailing blocks left out of the error only)
        sup = [{k: float(np.mean([b[k] for b in blocks[i * g:(i + 1) * g]])) for k in keys}
               for i in range(len(blocks) // g)]
        errs = window_balances(sup) if g > 1 else None
    else:
        errs = None
    arr = {k: np.array([b[k] for b in blocks], float) for k in keys}
    full = _window_values({k: float(np.mean(v)) for k, v in arr.items()})
    n = len(blocks)
    out = dict(full)
    for k in BALANCES:
        out[k + "_err"] = float("nan")
    if n > 2:
        loo = [_window_values({k: float((v.sum() - v[i]) / (n - 1)) for k, v in arr.items()}) for i in range(n)]
        for k in BALANCES:
            th = np.array([x[k] for x in loo])
            out[k + "_err"] = float(math.sqrt((n - 1) / n * np.sum((th - th.mean()) ** 2)))
    if errs:
        out.update({k + "_err": errs[k + "_err"] for k in BALANCES})
    out["balance_blocks"] = len(blocks) // g if errs or g == 1 else len(blocks)
    out.update({k: float(np.sum(arr[k])) for k in ("wall_work", "contact_work", "d_kinetic", "d_elastic")})
    return out


def average(blocks):
    """Mean of equal-strain blocks; *_err = standard error from their scatter
    (blocks of 0.25-0.5 strain are longer than the correlation time of the
    sheared cell, a few hundredths of a strain); *_std = RMS of the compute's
    in-time standard deviations."""
    keys = [k for k in blocks[0] if isinstance(blocks[0][k], (int, float))]
    row = {}
    nb = len(blocks)
    for k in keys:
        vals = np.array([b.get(k, np.nan) for b in blocks], float)
        if k.endswith("_std"):
            row[k] = float(np.sqrt(np.mean(vals ** 2)))
            continue
        row[k] = float(np.mean(vals))
        if k not in ("wall_time", "steps", "strain"):
            row[k + "_err"] = float(np.std(vals, ddof=1) / math.sqrt(nb)) if nb > 1 else float("nan")
    return row
