"""Tools that write next to a sweep's files must not change its points.
With the fake LIGGGHTS (fake_sweep.py), a finished `tiny` sweep, and for
each misuse the work directory compared file by file before and after:

- breathing.py --out inside a point's directory, or elsewhere inside the
  work directory: refused with one line, nothing written;
- a segment another tool wrote (marked written_by, as breathing.py's are)
  put into a point's directory: `table --rebuild` and `sweep run --recheck`
  refuse that point, naming the file, and its row stays as it was;
- a segment file beyond the segments a row was made from, unmarked (as the
  breathing.py of before wrote them): `table --rebuild` leaves it out, says
  so, and the row stays as it was (it moved mu7 0.4032 -> 0.3873 before);
- `state save` with --state the work directory or inside it, `state
  restore` with --work inside --state: refused, nothing changed.
"""
import csv
import os
import tempfile

from friction import sweep

import commands
from checklist import Checklist
from fake_sweep import LAUNCHER, Env, tree

check = Checklist("test_sweep_editing")


def rows(path):
    with open(path) as f:
        return {r["point"]: r for r in csv.DictReader(f)}


def foreign(seg, scale=0.8):
    """A segment that continues seg's cumulative values with other ones (mu7 scaled)."""
    out = dict(seg)
    out["samples"] = seg["samples"] + 50.0
    for k in ("mu7", "sigma_yx", "mu7_of_means", "phi"):
        out[k] = seg[k] * scale
    return out


with tempfile.TemporaryDirectory() as tmp:
    e = Env(tmp)
    work = e.work("work")
    rc, out = e.sweep("run", work)
    check(rc == 0, f"the fake sweep finishes its 3 points (exit {rc})")
    table = work + ".csv"
    before_rows = rows(table)
    nseg = int(before_rows["0"]["n_segments"])
    p0 = os.path.join(work, "point_00")

    # ---- breathing.py --out where the sweep would take its segments for the point's own
    for where in (p0, os.path.join(work, "breathing-z10")):
        before = tree(work)
        rc, stdout, err = commands.run(commands.study(
            "breathing", "tiny", "--preset", "tiny", "--point", "0", "--zeta", "10", "--segments", "1", "--work", work,
            "--out", where, "--launcher", LAUNCHER), env=e.env)
        check(commands.one_line_error(rc, stdout, err, "--out", "inside") and tree(work) == before,
              f"breathing.py --out {os.path.relpath(where, tmp)}: refused, nothing written "
              f"({(stdout + err).strip().splitlines()[-1][:160] if (stdout + err).strip() else rc})")

    # ---- a segment another tool wrote, in the point's directory
    last = sweep.read_json(os.path.join(p0, f"seg_{nseg - 1:02d}.json"))
    extra = os.path.join(p0, f"seg_{nseg:02d}.json")
    sweep.write_json(extra, dict(foreign(last), written_by="breathing.py (zeta 10, not the sweep)"))
    rc, out = e.sweep("table", work, "--rebuild")
    check(rc != 0 and "Traceback" not in out and f"seg_{nseg:02d}.json" in out and "not by the sweep" in out
          and rows(table)["0"] == before_rows["0"],
          f"table --rebuild with a marked foreign segment: the point refused, the file named, its row kept "
          f"(rc {rc}; mu7 {before_rows['0']['mu7']} -> {rows(table)['0']['mu7']})")
    rc, out = e.sweep("run", work, "--recheck")
    check(rc != 0 and "Traceback" not in out and "point 0 SKIPPED" in out and f"seg_{nseg:02d}.json" in out
          and rows(table)["0"] == before_rows["0"],
          f"run --recheck with it: point 0 skipped, naming the file, its row kept (rc {rc})")

    # ---- the same values unmarked (the breathing.py of before): beyond the row's segments
    sweep.write_json(extra, foreign(last))
    rc, out = e.sweep("table", work, "--rebuild")
    after = rows(table)
    check(rc == 0 and f"seg_{nseg:02d}.json" in out and "left out" in out
          and all(after["0"][k] == before_rows["0"][k] for k in ("mu7", "phi", "mu7_of_means", "n_segments")),
          f"table --rebuild with an unmarked segment beyond the row's {nseg}: left out and said, the row as it was "
          f"(rc {rc}; mu7 {before_rows['0']['mu7']} -> {after['0']['mu7']})")
    os.remove(extra)

    # ---- state save / restore onto the work directory itself
    for what, args in (("state save --state the work directory", ("save", work)),
                       ("state save --state inside the work directory", ("save", os.path.join(work, "state"))),
                       ("state restore --work inside --state", ("restore", os.path.join(work, "point_00")))):
        before = tree(work)
        cmd, other = args
        wd, st = (work, other) if cmd == "save" else (other, work)
        rc, stdout, err = commands.run(commands.friction("state", cmd, "tiny", "--preset", "tiny", "--work", wd,
                                                         "--state", st), env=e.env)
        check(rc != 0 and "Traceback" not in stdout + err and "overlap" in stdout + err and tree(work) == before,
              f"{what}: refused, nothing changed ({(stdout + err).strip()[-160:]})")
    rc, out = e.sweep("table", work, "--rebuild")
    check(rc == 0 and rows(table) == before_rows, "after all of it: the table as it was")

check.finish()
