"""The tools' commands as the tests start them (argv lists, run from any
directory with python/ and studies/hurley2015/ on PYTHONPATH, as CTest sets
it). With FRICTION_LEGACY=DIR, a checkout from before the package, the same
commands are that checkout's tools/*.py scripts, so that a regression test
can be run against the old code to show that it fails there."""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PY = sys.executable
LEGACY = os.environ.get("FRICTION_LEGACY")
# the old scripts of the package's commands
_OLD = {"sweep": "sweep.py", "table": "sweep.py table", "state": "sweep_state.py", "figures": "figures.py",
        "columns": "columns.py"}


def friction(*args):
    """argv of `tools/friction ARGS` (python3 -m friction ARGS)."""
    if LEGACY:
        script, *first = _OLD[args[0]].split()
        return [PY, os.path.join(LEGACY, "tools", script), *first, *args[1:]]
    return [PY, "-m", "friction", *args]


def study(name, *args):
    """argv of the study script studies/hurley2015/NAME.py with ARGS."""
    where = os.path.join(LEGACY, "tools") if LEGACY else os.path.join(ROOT, "studies", "hurley2015")
    return [PY, os.path.join(where, name + ".py"), *args]


def environment(**extra):
    """os.environ with the package and the studies on PYTHONPATH, plus extra."""
    path = os.pathsep.join([os.path.join(ROOT, "python"), os.path.join(ROOT, "studies", "hurley2015")]
                           + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    return dict(os.environ, PYTHONPATH=path, PYTHONDONTWRITEBYTECODE="1", MPLBACKEND="Agg", **extra)


def run(argv, env=None, timeout=300, cwd=None):
    """(exit status, standard output, standard error) of argv."""
    p = subprocess.run(argv, capture_output=True, text=True, errors="replace", env=env or environment(),
                       timeout=timeout, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def one_line_error(rc, out, err, *needles):
    """Exit != 0, no traceback, and the last line of the output saying every needle."""
    text = out + err
    lines = [line for line in err.splitlines() if line.strip()] or [line for line in text.splitlines() if line.strip()]
    return rc != 0 and "Traceback" not in text and bool(lines) and all(n in lines[-1] for n in needles)
