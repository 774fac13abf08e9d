"""Where the tools find the programs and the input scripts, the environment
they start them in, and run(): one liggghts-friction or lammps-friction run
under an MPI launcher.

  FRICTION_EXE          liggghts-friction      (default: build/liggghts-friction)
  FRICTION_LAMMPS_EXE   lammps-friction        (default: build/lammps-friction)
  FRICTION_LAMMPS_CHECK lammps-friction-check  (default: build/lammps-friction-check, tests/lammps/)
  FRICTION_RESTITUTION  friction-restitution   (default: build/friction-restitution)
  FRICTION_INPUTS       the input scripts      (default: inputs/)

The defaults are in the repository this package is in (python/friction/).
environment() is this process's environment, as it is for a user's run.
Only under the tests and CI, where tests/CMakeLists.txt sets FRICTION_TEST=1,
it adds Open MPI's permission to run as root (containers) and to start more
ranks than there are cores.
"""
import os
import shutil
import subprocess

from .errors import FrictionError

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

EXE = os.environ.get("FRICTION_EXE", os.path.join(ROOT, "build", "liggghts-friction"))
LAMMPS_EXE = os.environ.get("FRICTION_LAMMPS_EXE", os.path.join(ROOT, "build", "lammps-friction"))
LAMMPS_CHECK = os.environ.get("FRICTION_LAMMPS_CHECK", os.path.join(ROOT, "build", "lammps-friction-check"))
RESTITUTION = os.environ.get("FRICTION_RESTITUTION", os.path.join(ROOT, "build", "friction-restitution"))
INPUTS = os.environ.get("FRICTION_INPUTS", os.path.join(ROOT, "inputs"))

DEFAULT_LAUNCHER = "mpirun -np {np}"
# for the tests and CI only (FRICTION_TEST=1): containers run as root, and CI machines have few cores
TEST_MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
                "OMPI_MCA_rmaps_base_oversubscribe": "1"}


def in_tests():
    """True under CTest and CI (FRICTION_TEST=1)."""
    return os.environ.get("FRICTION_TEST") == "1"


def environment(**extra):
    """The environment of an engine run: this process's, plus TEST_MPI_ENV
    under the tests (in_tests()), plus `extra`."""
    env = dict(os.environ)
    if in_tests():
        env.update(TEST_MPI_ENV)
    env.update(extra)
    return env


def launcher_words(launcher, np):
    """The launcher's words with {np} replaced; FrictionError naming --launcher
    when it has other braces or its program is not on PATH."""
    try:
        words = launcher.format(np=np).split()
    except (KeyError, IndexError, ValueError) as e:
        raise FrictionError(f"--launcher '{launcher}': only {{np}} may stand in braces ({e})") from None
    if words and shutil.which(words[0]) is None:
        raise FrictionError(f"--launcher '{launcher}': '{words[0]}' is not a program on PATH")
    return words


def run(exe, args, np=1, launcher=DEFAULT_LAUNCHER, cwd=None, env=None, screen=None, timeout=None):
    """Runs `exe args` under `launcher` (an empty launcher: exe alone) in cwd,
    standard input closed. Its standard output and error go to the file
    `screen` or, without one, are returned as text (undecodable bytes
    replaced: LIGGGHTS sometimes prints garbage after an ERROR). Returns
    (exit status, text or None). subprocess.TimeoutExpired after timeout s."""
    cmd = launcher_words(launcher, np) + [exe] + [str(a) for a in args]
    env = env if env is not None else environment()
    if screen is not None:
        with open(screen, "w") as out:
            p = subprocess.run(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, timeout=timeout)
        return p.returncode, None
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       stdin=subprocess.DEVNULL, timeout=timeout, text=True, errors="replace")
    return p.returncode, p.stdout
