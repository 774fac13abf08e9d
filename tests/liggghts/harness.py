"""Runs liggghts-friction on a script and parses what it prints.

Used by the integration tests (each test is a script that CTest runs with
/usr/bin/python3). Environment: FRICTION_EXE (the executable), FRICTION_INPUTS
(the inputs/ directory); both are set by tests/CMakeLists.txt (defaults and
mpirun's environment: python/friction/engine.py).
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from friction import columns  # noqa: E402
from friction import engine as friction_env  # noqa: E402

EXE = friction_env.EXE
INPUTS = friction_env.INPUTS
_ENV = friction_env.environment()


class Result:
    def __init__(self, returncode, output, workdir):
        self.returncode = returncode
        self.output = output
        self.workdir = workdir

    def runs(self, names=None):
        """Thermo tables, one per `run`: dicts column -> list of floats. LIGGGHTS
        shortens the header names (f_walls[1] prints as walls[1]), so callers
        may pass `names`, the thermo_style keywords in order, to key by those."""
        tables = []
        # LIGGGHTS' own log: stdout may interleave MPI runtime messages
        log = os.path.join(self.workdir, "log.test")
        text = open(log, errors="replace").read() if os.path.exists(log) else self.output
        lines = text.splitlines()
        i = 0
        while i < len(lines):
            if lines[i].split()[:1] == ["Step"]:
                cols = lines[i].split()
                rows = []
                i += 1
                while i < len(lines):
                    parts = lines[i].split()
                    if len(parts) != len(cols):
                        break
                    try:
                        rows.append([float(p) for p in parts])
                    except ValueError:
                        break
                    i += 1
                keys = names if names and len(names) == len(cols) else cols
                tables.append({c: [r[k] for r in rows] for k, c in enumerate(keys)})
            else:
                i += 1
        return tables

    def printed(self, tag):
        """Values of lines `tag key value key value ...` printed by the script."""
        out = {}
        for line in self.output.splitlines():
            if line.startswith(tag + " "):
                parts = line.split()[1:]
                for k in range(0, len(parts) - 1, 2):
                    try:
                        out[parts[k]] = float(parts[k + 1])
                    except ValueError:
                        out[parts[k]] = parts[k + 1]
        return out

    def errors(self):
        return [line for line in self.output.splitlines() if line.startswith("ERROR")]


def run(script, np=1, variables=None, workdir=None, timeout=1800, exe=None):
    """Writes `script` to a file in `workdir` (a new temporary directory by
    default) and runs it with `np` MPI ranks. `variables` become -var options;
    `inputs` is always passed so scripts can include ${inputs}/.... `exe`: the
    program (default EXE, liggghts-friction; tests/lammps/ pass lammps-friction)."""
    workdir = workdir or tempfile.mkdtemp(prefix="friction-test-")
    path = os.path.join(workdir, "in.test")
    with open(path, "w") as f:
        f.write(script)
    args = ["mpirun", "-np", str(np), os.path.abspath(exe or EXE), "-in", "in.test", "-log", "log.test",
            "-var", "inputs", os.path.abspath(INPUTS)]
    for k, v in (variables or {}).items():
        args += ["-var", k, str(v)]
    proc = subprocess.run(args, cwd=workdir, env=_ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          stdin=subprocess.DEVNULL, timeout=timeout, text=True, errors="replace")
    return Result(proc.returncode, proc.stdout, workdir)


class Checks:
    """Collects named pass/fail checks and prints them; exit status 1 if any failed."""

    def __init__(self, name):
        self.name = name
        self.failed = 0
        self.count = 0

    def check(self, ok, what):
        self.count += 1
        if not ok:
            self.failed += 1
        print(("PASS " if ok else "FAIL ") + what, flush=True)
        return ok

    def done(self):
        print(f"{self.name}: {self.count - self.failed} passed, {self.failed} failed", flush=True)
        sys.exit(1 if self.failed else 0)


def block_mean_error(values, nblocks=10):
    """Mean and standard error of the mean from `nblocks` block averages (the
    blocks must be longer than the correlation time for the error to hold)."""
    n = len(values) // nblocks
    if n == 0:
        raise ValueError("too few values for block averaging")
    means = [sum(values[b * n:(b + 1) * n]) / n for b in range(nblocks)]
    m = sum(means) / nblocks
    var = sum((x - m) ** 2 for x in means) / (nblocks - 1)
    return m, (var / nblocks) ** 0.5


# The contact law and time step of lattice_script's cell (also used by tests
# that continue its restart files).
LATTICE_CONTACT_LAW = """fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 1e8
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz/stiffness tangential history tangential_damping off
pair_coeff * *
timestep 2e-7
"""

# The rest of lattice_script's cell, shared with the LAMMPS twin
# (tests/lammps/lmp_harness.py): neighbour settings and the groups bot and top
# (the wall rows, y < 1.2 mm and y > 7.2 mm), empty (no grain) and flow (the
# grains between the walls).
LATTICE_GROUPS = """neighbor 0.0002 bin
neigh_modify delay 0
region rb block INF INF INF 0.0012 INF INF units box
region rt block INF INF 0.0072 INF INF INF units box
region nowhere block INF INF 1.0 2.0 INF INF units box
group bot region rb
group top region rt
group empty region nowhere
group flow subtract all bot top
"""



def elastic_contact_time(model, meff, reff, v, ystar, k_stiffness, v_char):
    """Closed-form elastic collision time [s] of a contact with effective mass
    meff and radius reff at impact speed v, for LIGGGHTS' normal law `model`:
    Hertz, F = K delta^1.5 (K = 4/3 Y* sqrt(R*), or k_n sqrt(R*) for
    hertz/stiffness), t = 3.218 (m*/K)^0.4 v^-0.2; Hooke, F = k delta (k_n for
    hooke/stiffness, LIGGGHTS' k from Y* and the characteristic velocity for
    hooke), t = pi sqrt(m*/k). Undamped: a bound for choosing dt and run lengths."""
    import math
    if model in ("hertz", "hertz/stiffness"):
        k = (4 / 3 * ystar if model == "hertz" else k_stiffness) * math.sqrt(reff)
        return 3.218 * (meff / k) ** 0.4 * v ** -0.2
    k = k_stiffness if model == "hooke/stiffness" else \
        16 / 15 * math.sqrt(reff) * ystar * (15 * meff * v_char ** 2 / (16 * math.sqrt(reff) * ystar)) ** 0.2
    return math.pi * math.sqrt(meff / k)


def energy_window(keys, compute_opts=""):
    """A script block that samples compute dissipation at every step of a run of
    ${nsteps} and prints, at its start and end, step, the grains' total kinetic
    energy (translation + rotation) and the compute columns `keys` in full
    precision: the measurement of the collision energy-closure tests."""
    cols = " ".join(f"c_diss[{diss(k)}]" for k in keys)
    return (f"compute diss all dissipation every 1{(' ' + compute_opts) if compute_opts else ''}\n"
            "compute ke all ke\ncompute rke all erotate/sphere\nvariable etot equal c_ke+c_rke\n"
            f"thermo_style custom step v_etot {cols}\nthermo_modify format float %.16g\n"
            "thermo ${nsteps}\nrun ${nsteps}\n")

def lattice_script(boundary="p f p", walls_fix="", extra="", integrate_group="flow"):
    """A tiny deterministic cell (simple-cubic lattice of equal grains, walls =
    bottom and top rows) for argument and error tests; runs in a second."""
    return f"""
units si
atom_style sphere
atom_modify map array
boundary {boundary}
newton off
communicate single vel yes
region box block 0 0.0063 -0.001 0.014 0 0.0063 units box
create_box 1 box
lattice sc 0.00105
region fill block 0 0.0063 0 0.0085 0 0.0063 units box
create_atoms 1 region fill
set group all diameter 0.001
set group all density 2500
{LATTICE_CONTACT_LAW}{LATTICE_GROUPS}fix integ {integrate_group} nve/sphere
{walls_fix}
{extra}
thermo 50
run 100
"""


# Columns of compute dissipation's global vector (1-based, as c_ID[n]): from the
# one list, src/core/dissipation_columns.def, through python/friction/columns.py.
DISS_MEANS = columns.DISS_MEANS
DISS_EXTRAS = columns.DISS_EXTRAS


def diss(name, std=False):
    """c_ID index of a compute dissipation column: diss("nc") -> 22."""
    return columns.diss_index(name, std)


# A sheared packing of inputs/in.shear written to base.restart (the starting
# state of the restart-based tests and benchmarks).
PREPARE = """
include ${inputs}/shear_params.lmp
include ${inputs}/shear_pack.lmp
include ${inputs}/shear_start.lmp
run ${nshear}
print "prepared Vw ${Vw} dt ${dt} gap $(f_walls[5]) lx $(lx)"
write_restart base.restart
"""

# Head of a script that continues from a restart file of PREPARE; format with
# restart=<path>, vw=<wall speed>, then append the body.
CONTINUE_HEAD = """
include ${{inputs}}/shear_params.lmp
variable restart_file index {restart}
variable vwall equal {vw}
include ${{inputs}}/shear_restart.lmp
"""


def prepare(variables, np=1, timeout=3600):
    """Runs PREPARE; returns (result, printed values Vw dt gap lx, restart path)."""
    res = run(PREPARE, np=np, variables=variables, timeout=timeout)
    values = res.printed("prepared") if res.returncode == 0 else {}
    return res, values, os.path.join(res.workdir, "base.restart")


def loop_time(res):
    """LIGGGHTS' "Loop time" of the last run in a result [s]."""
    for line in reversed(res.output.splitlines()):
        if line.startswith("Loop time of"):
            return float(line.split()[3])
    raise RuntimeError("no loop time:\n" + res.output[-2000:])
