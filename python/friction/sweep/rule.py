"""When a point is done, and its row: the steady rule of docs/sweeps.md."""
import math

from ..stats import BALANCE_STEADY_KEY, STEADY_KEYS, average, decumulate, steady_window, window_balances


COST_KEYS = ("grain_steps_transient", "grain_steps_window", "grain_steps")


def relative_error(row, key):
    """The standard error of key's window mean over |the mean| (inf at a mean of 0)."""
    return row[key + "_err"] / abs(row[key]) if row[key] else math.inf


def parse_targets(text, columns):
    """--target KEY=REL[,KEY=REL...] -> {key: relative standard error}: keys
    with a standard error in the table (`columns`), errors in (0, 1);
    ValueError naming what is wrong."""
    out = {}
    for part in text.split(","):
        key, sep, value = part.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ValueError(f"'{part}' is not KEY=REL (e.g. mu7=0.005)")
        if key not in columns or key + "_err" not in columns:
            have = [c for c in columns if c + "_err" in columns and c in ("mu7", "phi", "Z", "gn_norm", "gs_norm",
                                                                          "mu_wall", "I", "mu6_of_means")]
            raise ValueError(f"'{key}' is not a quantity with a standard error in the table "
                             f"(e.g. {', '.join(have)})")
        try:
            rel = float(value)
        except ValueError:
            raise ValueError(f"{key}={value!r}: the target is a relative standard error, a number") from None
        if not (0.0 < rel < 1.0):
            raise ValueError(f"{key}={value}: give a relative standard error in (0, 1), e.g. 0.005 for 0.5 %")
        if key in out:
            raise ValueError(f"'{key}' given twice")
        out[key] = rel
    return out


def point_cost(segs, start, grains):
    """A point's cost that needs no clock: the grain-steps (grains x steps) of
    its segments before the steady window (the transient, whose segments the
    window leaves out), of the window, and in all."""
    before = sum(s["steps"] for s in segs[:start]) * grains
    window = sum(s["steps"] for s in segs[start:]) * grains
    return dict(zip(COST_KEYS, (before, window, before + window)))


def judge(segs, pr, num, min_tP=0.0):
    """(finished, row) of a point after its segments `segs` at preset pr
    (config.PRESETS) with the scene numbers num (config.scene_numbers).

    Finished when (a) at least min_segments ran, the steady window is
    accepted (steady_window), it spans at least min_window_tP pressure
    times, both walls carry the set pressure in it (momentum balance:
    |<sigma>/P - 1| <= max(3 err, wall_tol) at top and bottom) and the
    relative standard error of mu7 is <= rel_err (with pr["targets"], a
    {key: relative error} of the user's, each of those instead: targets_met
    in the row says whether they are); or (b) max_segments ran
    and the total time is >= max_tP pressure times (steady = 0 unless (a)'s
    tests pass). The time bounds matter at high I, where the grain gas
    sloshes between the walls with a period of tens of t_P. With --min-tP T
    (min_tP) neither ends a point before it ran T pressure times in all."""
    n = len(segs)
    blocks = decumulate(segs)
    keys = STEADY_KEYS
    if pr.get("momentum_tol") is not None and blocks and all(BALANCE_STEADY_KEY in b for b in blocks[1:]):
        keys = STEADY_KEYS + (BALANCE_STEADY_KEY,)
    # segment 0 is dropped: from rest, or (sweep run --warm-start) from a
    # neighbouring point's state, where the walls adjust to the new speed
    # (measured: kept in the window, it biased mu_wall by -11 % at high I,
    # docs/notes/2026-12-time-to-a-curve.md)
    # pr["warm_slow_first"] = 0 (not in any preset: studies/hurley2015/rejudge.py --keep-warm-seg0) lets
    # the window begin with segment 0 where it is a warm start at the preset's coarse time step
    # (dtfrac_slow: the walls slower than sqrt(P/rho)), and such a point needs one segment less
    first = 1
    if segs and segs[0].get("start") == "warm" and segs[0].get("dt", num["dt"]) > num["dt"] * (1 + 1e-9):
        first = int(pr.get("warm_slow_first", 1))
    start, accepted = steady_window(blocks, keys, pr["min_blocks"], pr["rel_err"], first)
    row = average(blocks[start:])
    tP = num["tP"]

    def seg_tP(s):  # a segment's duration [t_P]: its own dt (preset quick: per point), else the preset's
        return s["steps"] * s.get("dt", num["dt"]) / tP
    block_tP = seg_tP(segs[-1]) if segs else 1.0
    row.update(window_balances(blocks[start:], math.ceil(pr.get("balance_block_tP", 0) / block_tP)))
    window_tP = sum(seg_tP(s) for s in segs[start:])
    total_tP = sum(seg_tP(s) for s in segs)
    walls_ok = all(abs(row[k] - 1.0) <= max(3 * row[k + "_err"], pr["wall_tol"])
                   for k in ("sigma_top_over_P", "sigma_bottom_over_P"))
    # the target errors: the preset's rel_err of mu7, or the user's per quantity (--target)
    errors_met = all(relative_error(row, k) <= t for k, t in (pr.get("targets") or {"mu7": pr["rel_err"]}).items())
    # momentum balance in x: the walls' shear stress against the bulk's total
    # (within momentum_tol or 2 standard errors); tables without it: not tested
    tol = pr.get("momentum_tol")
    shear_ok = tol is None or "r_shear" not in row or not math.isfinite(row["r_shear"]) or \
        abs(row["r_shear"]) <= max(tol, 2 * row["r_shear_err"])
    steady = accepted and walls_ok and shear_ok and window_tP >= pr["min_window_tP"]
    # the cost in grain-steps (the load-free cost: every grain of the cell, walls included, each step)
    row.update(point_cost(segs, start, pr["N"]))
    row.update(steady=int(steady), window_start=start, n_segments=n, window_tP=window_tP,
               strain_window=sum(s["strain"] for s in segs[start:]),
               strain_total=sum(s["strain"] for s in segs), wall_time=sum(s["wall_time"] for s in segs))
    row.update(targets_met=int(errors_met))
    # the segregation at the window's end, not its mean (segments of an older build: none)
    row.pop("segregation_end", None)
    if segs and "segregation_end" in segs[-1]:
        row["segregation_end"] = segs[-1]["segregation_end"]
    row.pop("segregation_end_err", None)
    finished = ((n >= pr["min_segments"] - (1 - first) and steady and errors_met)
                or (n >= pr["max_segments"] and total_tP >= pr["max_tP"])) and total_tP >= min_tP
    return finished, row
