"""The sweep's command line: `tools/friction sweep run|slurm|table|presets|datasets`
and `tools/friction table` (the same as `sweep table`).

  tools/friction sweep run ds1 --preset reduced --np 1
  tools/friction sweep run ds1 --preset paper --points 3,4   # some points only
  tools/friction sweep slurm ds1 --preset paper --np 32 > ds1.sbatch
  tools/friction table ds1 --preset reduced             # write the CSV again from the points' rows
  tools/friction table ds1 --preset reduced --rebuild   # ... and each row from its segments first
  tools/friction sweep presets                          # the presets (datasets: the data sets), markdown

Work goes to runs/<dataset>-<preset>/ (--work), the table to
results/<dataset>-<preset>.csv (--csv); the run exits 1 while any point did
not finish (rerun the same command to resume). See docs/sweeps.md.
"""
import argparse
import math
import os

from ..engine import DEFAULT_LAUNCHER, ROOT
from . import config as cfg
from . import slurm
from .errors import SweepError
from .lock import DEFAULT_TIMEOUT
from .rule import parse_targets
from .runner import Sweep, check_engine, default_name, probe_writable
from .schema import TABLE_COLUMNS


def add_common(p):
    p.add_argument("dataset")
    p.add_argument("--preset", default="reduced")
    p.add_argument("--np", type=int, default=1, help="MPI ranks per LIGGGHTS run")
    p.add_argument("--engine", default="liggghts", choices=("liggghts", "lammps"),
                   help="the engine that runs the points: LIGGGHTS (inputs/*.lmp) or LAMMPS (inputs/lammps/*.lmp, "
                        "gran/hertz/history); default %(default)s")
    p.add_argument("--work", default=None, help="work directory (default runs/<dataset>-<preset>, with -lammps "
                                                "on LAMMPS)")
    p.add_argument("--csv", default=None, help="table (default results/<dataset>-<preset>.csv, with -lammps on "
                                               "LAMMPS)")
    p.add_argument("--launcher", default=DEFAULT_LAUNCHER, help="MPI launcher; {np} is replaced")
    p.add_argument("--lock-timeout", type=float, default=DEFAULT_TIMEOUT, metavar="SECONDS",
                   help="how long to wait for the work directory's pack.lock while another sweep holds it "
                        "(default %(default)g)")


def add_table(p):
    add_common(p)
    p.add_argument("--rebuild", action="store_true",
                   help="recompute every finished point's row from its segments first")


def add_parsers(sub):
    """The `sweep` command (with its own sub-commands) and `table`."""
    sweep = sub.add_parser("sweep", help="run a data set's points (docs/sweeps.md)", description=__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
    what = sweep.add_subparsers(dest="sweep_command", required=True)
    r = what.add_parser("run", help="run (or resume) the points")
    add_common(r)
    r.add_argument("--points", default=None, help="comma-separated point indices (default: all)")
    r.add_argument("--recheck", action="store_true",
                   help="judge finished points again by today's steady rule and extend those it does not "
                        "accept from their last segment")
    r.add_argument("--min-tP", type=float, default=0.0, metavar="T",
                   help="no point finishes before it has run T pressure times t_P in all; finished shorter "
                        "ones are reopened and continued from their last segment (a longer average, e.g. at "
                        "high I where the grain gas sloshes); their rows then come from the longer window")
    r.add_argument("--target", default=None, metavar="KEY=REL[,KEY=REL...]",
                   help="finish a point when each named quantity's relative standard error over the steady "
                        "window is at most REL (e.g. mu7=0.005,phi=0.002), instead of the preset's rel_err of "
                        "mu7; with --recheck, finished points are judged by them and extended")
    r.add_argument("--warm-start", nargs="?", const="", default=None, metavar="DIR",
                   help="start each point not yet begun from the last state of point K+1 (the next higher I) of "
                        "this work directory (or of DIR, a work directory or saved state of the same packing) "
                        "when that point is finished, else from the packing; segment 0 may then be in the "
                        "steady window. Give --points from high I to low (e.g. 25,24,...) to chain them")
    r.add_argument("--max-segments", type=int, default=None, metavar="N",
                   help="segments a point may run before it stops short of its targets (default: the preset's)")
    s = what.add_parser("slurm", help="print a Slurm array job, one task per point")
    add_common(s)
    s.add_argument("--time", default="24:00:00", help="Slurm time limit per array task")
    add_table(what.add_parser("table", help="write the table again (= tools/friction table)"))
    c = what.add_parser("cost", help="the data sets' cost in grain-steps from their tables (transient, window, "
                                     "total; each against the first)")
    c.add_argument("tables", nargs="+", help="sweep tables (CSV)")
    c.add_argument("--points", default=None, help="comma-separated point indices: the cost of those points only")
    what.add_parser("presets", help="the presets as a markdown table")
    what.add_parser("datasets", help="the data sets as a markdown table")
    add_table(sub.add_parser("table", help="write a sweep's table again from its points (--rebuild: from their "
                                           "segments)"))


def parse_points(text, n):
    """--points: comma-separated indices in 0..n-1, in order, without repeats; SweepError otherwise."""
    try:
        points = [int(p) for p in text.split(",")]
    except ValueError:
        raise SweepError(f"--points '{text}': expected comma-separated point indices, "
                         f"integers in 0..{n - 1} (e.g. --points 3,4)") from None
    bad = [p for p in points if not 0 <= p < n]
    if bad:
        raise SweepError(f"--points {bad} outside 0..{n - 1}")
    return list(dict.fromkeys(points))


def paths(args):
    """(work, csv) of the arguments, absolute."""
    name = default_name(args.dataset, args.preset, args.engine)
    return (os.path.abspath(args.work or os.path.join(ROOT, "runs", name)),
            os.path.abspath(args.csv or os.path.join(ROOT, "results", name + ".csv")))


def main(args, out):
    """Runs the parsed command; returns the exit status (0, or 1 with the
    reason raised as SweepError)."""
    command = getattr(args, "sweep_command", None) or "table"
    if command == "cost":
        from .cost import markdown
        points = parse_points(args.points, 10 ** 6) if args.points is not None else None
        out.write(markdown(args.tables, points) + "\n")
        return 0
    if command in ("presets", "datasets"):
        out.write((cfg.presets_markdown() if command == "presets" else cfg.datasets_markdown()) + "\n")
        return 0
    if args.np < 1:
        raise SweepError("--np must be >= 1")
    if not args.lock_timeout >= 0:
        raise SweepError(f"--lock-timeout {args.lock_timeout:g}: give a number of seconds >= 0")
    if command == "run" and not (math.isfinite(args.min_tP) and args.min_tP >= 0):
        raise SweepError(f"--min-tP {args.min_tP:g}: give a number of pressure times >= 0")
    points = None
    if command == "run" and args.points is not None and args.dataset in cfg.DATASETS:
        points = parse_points(args.points, len(cfg.DATASETS[args.dataset]["I"]))
    if command == "slurm":
        Sweep.check_names(args.dataset, args.preset)
        work, csv_path = paths(args)
        probe_writable(work, "the work directory", "choose another with --work")  # Slurm writes its logs there
        check_engine(args.engine, cfg.DATASETS[args.dataset], args.dataset)
        out.write(slurm.script(args.dataset, args.preset, len(cfg.DATASETS[args.dataset]["I"]), args.np, work,
                               csv_path, args.time, args.lock_timeout, args.engine))
        return 0
    sw = Sweep(args.dataset, args.preset, args.np, args.work, args.csv, args.launcher,
               lock_timeout=args.lock_timeout, engine=args.engine)
    if command == "table":
        sw.check_table()
        skipped = (sw.rebuild_rows() or []) if args.rebuild else []
        skipped += [s for s in sw.write_table() if s[0] not in dict(skipped)]
        if skipped:
            raise SweepError(f"table {sw.csv} written without {len(skipped)} point(s): "
                             + "; ".join(f"point {k}: {why}" for k, why in skipped))
        return 0
    sw.check_run()
    if args.target is not None:
        try:
            sw.pr = dict(sw.pr, targets=parse_targets(args.target, TABLE_COLUMNS))
        except ValueError as e:
            raise SweepError(f"--target: {e}") from None
    if args.max_segments is not None:
        if args.max_segments < sw.pr["min_segments"]:
            raise SweepError(f"--max-segments {args.max_segments}: at least the preset's min_segments "
                             f"({sw.pr['min_segments']})")
        sw.pr = dict(sw.pr, max_segments=args.max_segments)
    if args.warm_start:
        if not os.path.isdir(args.warm_start):
            raise SweepError(f"--warm-start {args.warm_start}: not a directory (a work directory or saved state "
                             "with point_KK/ directories)")
        sw.warm = os.path.abspath(args.warm_start)
    elif args.warm_start == "":
        sw.warm = ""
    sw.recheck = args.recheck or args.min_tP > 0
    sw.min_tP = args.min_tP
    unfinished = sw.run(points)
    if unfinished:
        raise SweepError(f"{len(unfinished)} of {len(points) if points else len(sw.ds['I'])} points "
                         "did not finish (" + "; ".join(f"point {k}: {why}" for k, why in unfinished)
                         + "). Rerun the same command to retry the failed ones: each resumes from its last finished "
                         "segment" + ("; a skipped one needs what its message says first (a file repaired or deleted, or its "
                                      "own preset or --work)"
                                      if any(why.startswith("skipped") for _, why in unfinished) else ""))
    return 0
