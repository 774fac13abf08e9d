"""A data set's cost in grain-steps, from its table (issue 28: the cost that
needs no clock). A row's cost is rule.point_cost's: grains x the steps of its
segments before the steady window (the transient), in the window, in all.
Tables written before those columns hold what gives them: grains,
steps_per_segment, n_segments and window_start (every segment of a point has
steps_per_segment steps); a table with both must agree.

    tools/friction sweep cost TABLE [TABLE ...]

prints, per table, its finished points and the three sums, and each total
against the first table's."""
import math

from .. import tableio
from ..tableio import TableError
from .rule import COST_KEYS

NEEDED = ("grains", "steps_per_segment", "n_segments", "window_start")


def row_cost(row, path):
    """(transient, window, total) grain-steps of one finished row (a dict of
    floats); TableError naming the table, the point and the column when a
    cell is missing, not finite or inconsistent."""
    where = f"{path}: point {row.get('point', float('nan')):.0f}"
    for c in NEEDED:
        v = row.get(c, math.nan)
        if not (math.isfinite(v) and v >= 0 and v == math.floor(v)):
            raise TableError(f"{where}: {c} = {v:g} is not a count: no cost for it")
    if row["window_start"] > row["n_segments"]:
        raise TableError(f"{where}: window_start {row['window_start']:g} > n_segments {row['n_segments']:g}")
    per_segment = row["grains"] * row["steps_per_segment"]
    derived = (per_segment * row["window_start"], per_segment * (row["n_segments"] - row["window_start"]),
               per_segment * row["n_segments"])
    if all(k in row and math.isfinite(row[k]) for k in COST_KEYS):
        stored = tuple(row[k] for k in COST_KEYS)
        if any(abs(a - b) > 1e-9 * max(1.0, b) for a, b in zip(stored, derived)):
            raise TableError(f"{where}: its {', '.join(COST_KEYS)} {stored} disagree with grains x "
                             f"steps_per_segment x its segments {derived}: a table edited by hand?")
    return derived


def table_cost(path, points=None):
    """{points, transient, window, total} over the finished (status ok) rows
    (of the point indices `points` only, when given: each must be finished)."""
    t = tableio.read(path, ("status",) + NEEDED + (("point",) if points is not None else ()))
    rows = [r for r in t.rows() if r["status"] == "ok"]
    if points is not None:
        have = {int(r["point"]) for r in rows}
        missing = [k for k in points if k not in have]
        if missing:
            raise TableError(f"{path}: point{'s' if len(missing) > 1 else ''} {', '.join(map(str, missing))} of "
                             "--points not finished (status ok) in it: no cost to compare")
        rows = [r for r in rows if int(r["point"]) in points]
    if not rows:
        raise TableError(f"{path}: no finished points (status ok) among its {t.nrows} rows: no cost")
    sums = [0.0, 0.0, 0.0]
    for r in rows:
        for k, v in enumerate(row_cost(r, path)):
            sums[k] += v
    return dict(points=len(rows), transient=sums[0], window=sums[1], total=sums[2])


def markdown(paths, points=None):
    """The cost table of the tables at paths (of the point indices `points` only, when given), each total
    against the first's."""
    costs = [(p, table_cost(p, points)) for p in paths]
    first = costs[0][1]["total"]
    lines = ["| table | points | transient [grain-steps] | window [grain-steps] | total [grain-steps] | "
             "total / first |", "|---|---|---|---|---|---|"]
    for p, c in costs:
        lines.append(f"| {p} | {c['points']} | {c['transient']:.4g} | {c['window']:.4g} | {c['total']:.4g} | "
                     f"{c['total'] / first:.3f} |")
    return "\n".join(lines)
