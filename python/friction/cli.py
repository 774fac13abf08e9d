"""The tools' one command line: `python3 -m friction COMMAND ...` (or
tools/friction COMMAND ..., which puts this package on PYTHONPATH).

  sweep run|slurm|table|presets|datasets   the shear sweeps (docs/sweeps.md)
  table       a sweep's table written again (= sweep table)
  state       save|restore a sweep's progress (results/sweep-state/)
  figures     Figures 3b-8 and fits.md from the DS1 and DS2 tables
  columns     generate|check the files generated from src/core/*_columns.def
  profiles    run|plot the profiles across the gap of a sweep point
  tutorials   LIGGGHTS' own tutorials with compute dissipation added
  lammps-examples  LAMMPS' own granular examples with compute dissipation added
  rolling     DS3 (rolling resistance) against DS1: figures and rolling.md
  fields      pictures of the dissipation field (compute dissipation/atom, dissipation/local)

Library code raises FrictionError; here it becomes one line
`friction COMMAND: ...` on standard error and exit status 1 (warnings:
`friction COMMAND: warning: ...`, exit status unchanged).
"""
import argparse
import os
import sys

from .errors import FrictionError


def warn(command, lines):
    for line in lines:
        print(f"friction {command}: warning: {line}", file=sys.stderr, flush=True)


# ---- state
def add_state(sub):
    p = sub.add_parser("state", help="save or restore a sweep's progress (results/sweep-state/)")
    p.add_argument("state_command", choices=["save", "restore"])
    p.add_argument("dataset")
    p.add_argument("--preset", default="fast")
    p.add_argument("--work", default=None, help="work directory (default runs/<dataset>-<preset>)")
    p.add_argument("--state", default=None, help="state directory (default results/sweep-state/<dataset>-<preset>)")


def state_main(a, out):
    from .engine import ROOT
    from .sweep import state
    name = f"{a.dataset}-{a.preset}"
    work = os.path.abspath(a.work or os.path.join(ROOT, "runs", name))
    where = os.path.abspath(a.state or os.path.join(ROOT, "results", "sweep-state", name))
    if a.state_command == "save":
        n, gone = state.save(work, where)
        out.write(f"friction state: saved {n} files of {name} to {os.path.relpath(where, ROOT)}"
                  + (f"; removed {len(gone)} no longer in the work directory ({', '.join(gone[:4])}"
                     f"{', ...' if len(gone) > 4 else ''})" if gone else "") + "\n")
    else:
        n = state.restore(where, work)
        out.write(f"friction state: restored {n} files of {name} to {os.path.relpath(work, ROOT)}\n")
    return 0


# ---- figures
def add_figures(sub):
    p = sub.add_parser("figures", help="Figures 3b-8 and fits.md from two sweep tables",
                       description="Figures 3b-8 of Hurley & Andrade (2015) and the fits, from sweep tables: "
                                   "fig3b.png ... fig8.png and fits.md (the fit parameters with their "
                                   "uncertainties) into --out. Points with steady = 0 are drawn hollow and left "
                                   "out of the fits.")
    p.add_argument("--ds1", required=True, help="DS1's table (results/ds1-<preset>.csv)")
    p.add_argument("--ds2", required=True, help="DS2's table")
    p.add_argument("--out", required=True, help="directory for the figures and fits.md")


def load_pair(ds1, ds2, need, finite, command):
    """{"ds1": table, "ds2": table} of the finished rows of both, each row
    with a non-finite needed number left out (named in a warning);
    FrictionError for a table without finished rows. A table whose `dataset`
    is not the option's, and one without steady points, are warned of."""
    from . import tableio
    from .stats import steady
    data = {}
    for name, path in (("ds1", ds1), ("ds2", ds2)):
        try:
            t = tableio.load(path, need, finite)
        except tableio.TableError as e:
            raise FrictionError(f"--{name} {e}") from None
        warn(command, t.warnings)
        tableio.require_rows(t, f"--{name}")
        sets = sorted(set(t["dataset"])) if "dataset" in t else []
        if sets and sets != [name]:
            warn(command, [f"--{name} {path} holds data set {', '.join(sets)}, not {name}"])
        if not len(steady(t, "I")[0]):
            warn(command, [f"--{name} {path}: none of its {t.nrows} finished points is steady: drawn hollow, "
                           "left out of every fit"])
        data[name] = t
    return data


def figures_main(a, out):
    from . import plots
    data = load_pair(a.ds1, a.ds2, plots.NEED, plots.NUMBERS, "figures")
    report, _ = plots.figures(data, a.out)
    with open(os.path.join(a.out, "fits.md"), "w") as f:
        f.write("# Fits (tools/friction figures)\n\n" + "\n".join(f"- {r}" for r in report) + "\n")
    out.write("\n".join(report) + "\n")
    return 0


# ---- columns
def add_columns(sub):
    p = sub.add_parser("columns", help="the files generated from src/core/*_columns.def")
    p.add_argument("columns_command", choices=["generate", "check"])


def columns_main(a, out):
    from . import columns
    stale = columns.update(write=a.columns_command == "generate")
    if a.columns_command == "generate":
        for rel in stale:
            out.write(f"friction columns: wrote {rel}\n")
        return 0
    if stale:
        out.write("friction columns: out of date (run tools/friction columns generate): " + ", ".join(stale) + "\n")
        return 1
    return 0


def parser():
    from . import fields, lammps_examples, profiles, rolling, tutorials
    from .sweep import cli as sweep_cli
    ap = argparse.ArgumentParser(prog="friction", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    sweep_cli.add_parsers(sub)
    add_state(sub)
    add_figures(sub)
    add_columns(sub)
    profiles.add_parser(sub)
    tutorials.add_parser(sub)
    lammps_examples.add_parser(sub)
    rolling.add_parser(sub)
    fields.add_parser(sub)
    return ap


def main(argv=None):
    """Runs one command -> its exit status."""
    try:
        ap = parser()
    except FrictionError as e:  # a column list that cannot be read (src/core/*_columns.def)
        print(f"friction: {e}", file=sys.stderr)
        return 1
    a = ap.parse_args(argv)
    try:
        if a.command in ("sweep", "table"):
            from .sweep import cli as sweep_cli
            return sweep_cli.main(a, sys.stdout)
        if a.command == "profiles":
            from . import profiles
            return profiles.main(a, sys.stdout)
        if a.command == "tutorials":
            from . import tutorials
            return tutorials.main(a, sys.stdout)
        if a.command == "lammps-examples":
            from . import lammps_examples
            return lammps_examples.main(a, sys.stdout)
        if a.command == "rolling":
            from . import rolling
            return rolling.main(a, sys.stdout)
        if a.command == "fields":
            from . import fields
            return fields.main(a, sys.stdout)
        return {"state": state_main, "figures": figures_main, "columns": columns_main}[a.command](a, sys.stdout)
    except FrictionError as e:
        print(f"friction {a.command}: {e}", file=sys.stderr, flush=True)
        return 1
    except KeyboardInterrupt:
        print(f"friction {a.command}: interrupted"
              + ("; rerun the same command to resume (finished segments are kept)" if a.command == "sweep" else ""),
              file=sys.stderr, flush=True)
        return 1
