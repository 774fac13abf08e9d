"""Runs liggghts-friction on a script and parses what it prints.

Used by the integration tests (each test is a script that CTest runs with
/usr/bin/python3). Environment: FRICTION_EXE (the executable), FRICTION_INPUTS
(the inputs/ directory); both are set by tests/CMakeLists.txt (defaults and
mpirun's environment: python/friction/engine.py). Also:

  FRICTION_PACKINGS  a directory of shared packings (the CTest fixture
                     `packings`, tests/liggghts/pack_cells.py): a script that
                     includes ${inputs}/shear_pack.lmp right after
                     shear_params.lmp reads the packing of its parameters from
                     there instead of packing (see packed_head); without the
                     directory or that packing, it packs as before.
  FRICTION_KEEP_TMP  1: keep the temporary directories of the runs (printed
                     at exit); by default they are removed when the test ends,
                     passed or failed.
"""
import atexit
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor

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
        shortens the header names (f_ID[n] prints as ID[n]), so callers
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
                    if lines[i].startswith(("WARNING", "compute dissipation", "fix pressure/wall")):
                        i += 1  # a message printed during the run (e.g. check_forces' line): the table goes on
                        continue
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


_TMP_ROOT = []
_TMP_LOCK = threading.Lock()


def _remove_tmp():
    for root in _TMP_ROOT:
        if os.environ.get("FRICTION_KEEP_TMP") == "1":
            print(f"FRICTION_KEEP_TMP=1: the runs' directories are kept in {root}", flush=True)
        else:
            shutil.rmtree(root, ignore_errors=True)


def _on_term(signum, frame):
    sys.exit(128 + signum)  # CTest's timeout (SIGTERM): atexit still removes the directories


if threading.current_thread() is threading.main_thread():
    for _sig in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(_sig) in (signal.SIG_DFL, None):
            signal.signal(_sig, _on_term)


def _remove_stale():
    """The roots of test processes that were killed (CTest's timeout sends
    SIGKILL, which no atexit sees): friction-test-PID-* of a PID that is gone,
    unless made with FRICTION_KEEP_TMP=1 (a file KEEP in it)."""
    base = tempfile.gettempdir()
    for name in os.listdir(base):
        m = re.match(r"friction-test-(\d+)-", name)
        path = os.path.join(base, name)
        if not m or os.path.exists(os.path.join(path, "KEEP")):
            continue
        try:
            os.kill(int(m.group(1)), 0)
        except ProcessLookupError:
            shutil.rmtree(path, ignore_errors=True)
        except OSError:
            pass


def tmpdir(prefix="run-"):
    """A new directory under this process' temporary root, which is removed at
    exit (normal end, failure, exception, SIGTERM; after a SIGKILL, by the next
    test that starts) unless FRICTION_KEEP_TMP=1."""
    with _TMP_LOCK:
        if not _TMP_ROOT:
            _remove_stale()
            root = tempfile.mkdtemp(prefix=f"friction-test-{os.getpid()}-")
            if os.environ.get("FRICTION_KEEP_TMP") == "1":
                open(os.path.join(root, "KEEP"), "w").close()
            _TMP_ROOT.append(root)
            atexit.register(_remove_tmp)
    return tempfile.mkdtemp(prefix=prefix, dir=_TMP_ROOT[0])


def run(script, np=1, variables=None, workdir=None, timeout=1800, exe=None, packing=True):
    """Writes `script` to a file in `workdir` (a new temporary directory by
    default, see tmpdir) and runs it with `np` MPI ranks (mpirun; one rank: the
    program alone). `variables` become -var options;
    `inputs` is always passed so scripts can include ${inputs}/.... `exe`: the
    program (default EXE, liggghts-friction; tests/lammps/ pass lammps-friction).
    A script that packs a cell of inputs/in.shear reads its shared packing
    instead when FRICTION_PACKINGS has it (packed_head), unless `packing` is False."""
    workdir = workdir or tmpdir()
    exe = os.path.abspath(exe or EXE)
    if packing:
        script = use_packing(script, variables or {}, exe)
    path = os.path.join(workdir, "in.test")
    with open(path, "w") as f:
        f.write(script)
    # one rank: the executable alone (an MPI singleton), which starts in a fifth of mpirun's time
    launch = ["mpirun", "-np", str(np)] if np != 1 else []
    args = launch + [exe, "-in", "in.test", "-log", "log.test", "-var", "inputs", os.path.abspath(INPUTS)]
    for k, v in (variables or {}).items():
        args += ["-var", k, str(v)]
    proc = subprocess.run(args, cwd=workdir, env=_ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          stdin=subprocess.DEVNULL, timeout=timeout, text=True, errors="replace")
    return Result(proc.returncode, proc.stdout, workdir)


def run_many(jobs, workers=None):
    """Runs independent scripts at the same time: `jobs` is a list of dicts of
    run's keyword arguments (script=..., np=..., ...); returns their Results in
    the same order. `workers`: how many at once (default FRICTION_JOBS, else 2,
    the PROCESSORS tests/CMakeLists.txt gives a test that uses it)."""
    workers = workers or int(os.environ.get("FRICTION_JOBS", "2"))
    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        return list(pool.map(lambda job: run(**job), jobs))


# ---- shared packings (the CTest fixture `packings`) --------------------------
# Stages (1)-(4) of inputs/in.shear (shear_pack.lmp) depend on the parameters of
# shear_params.lmp but I, strain (stage 5), every and nthermo (output only).
# pack_cells.py packs each cell of PACKED_CELLS on one rank (deterministic) and
# writes it to FRICTION_PACKINGS/<key>/packed.restart; a script run with the
# same parameters on the same engine reads it (any rank count) instead of
# packing. The packing is the same on every run of the fixture, not the one a
# two-rank packing would give: a test's numbers do not depend on it beyond
# its statistics.
PACK_INCLUDE = {"liggghts": "include ${inputs}/shear_pack.lmp\n",
                "lammps": "include ${inputs}/lammps/shear_pack.lmp\n"}
PARAMS_INCLUDE = "include ${inputs}/shear_params.lmp\n"
NOT_PACKING = ("I", "strain", "every", "nthermo")

# What stage (4) leaves, re-created around the restart file: fix integ, fix
# walls (vx v_vwall = 0, the wall speed stage (5) sets), the packing's thermo
# settings and the line shear_pack.lmp prints (tests read dt from it). `run 0`:
# the walls' gap is current for shear_start.lmp.
PACKED_HEAD = {"liggghts": """print "in.shear: N ${{N}} L ${{L}} Lz ${{Lz}} kn ${{kn}} gamman ${{gn}} t_c ${{tc}} dt ${{dt}} t_P ${{tP}}"
processors      * 1 *
read_restart    {restart}
newton          off
communicate     single vel yes
neighbor        $(0.2*v_d) bin
neigh_modify    delay 0
include ${{inputs}}/contact_law.lmp
timestep ${{dt}}
""", "lammps": """print "in.shear: N ${{N}} L ${{L}} Lz ${{Lz}} kn ${{kn}} gamman ${{gn}} t_c ${{tc}} dt ${{dt}} t_P ${{tP}}"
processors      * 1 *
newton          off
read_restart    {restart}
comm_modify     vel yes
neighbor        $(0.2*v_d) bin
neigh_modify    delay 0
include ${{inputs}}/lammps/contact_law.lmp
timestep ${{dt}}
"""}
PACKED_TAIL = """print "in.shear: walls bottom $(count(bot)) top $(count(top)) flowing $(count(flow)) (packing {key})"
variable vwall equal 0.0
fix integ flow nve/sphere
fix walls all pressure/wall bottom bot top top pressure ${{P}} vx v_vwall
thermo_style    custom step atoms ke f_walls[${{col_wall_sigma_top}}] f_walls[${{col_wall_gap}}] f_walls[${{col_wall_vy}}]
thermo_modify   lost error norm no
thermo          ${{nthermo}}
run 0
"""


def _param_defaults():
    out = {}
    for line in open(os.path.join(INPUTS, "shear_params.lmp")):
        m = re.match(r"variable\s+(\w+)\s+index\s+(\S+)", line)
        if m:
            out[m.group(1)] = m.group(2)
    return out


def _canon(v):
    try:
        return repr(float(v))
    except (TypeError, ValueError):
        return str(v)


def engine_of(exe):
    return "lammps" if "lammps" in os.path.basename(exe) else "liggghts"


def packing_key(variables, engine):
    """The name of a cell's packing: its engine and the packing parameters
    (shear_params.lmp's defaults overridden by `variables`, as numbers)."""
    params = _param_defaults()
    params.update({k: v for k, v in variables.items() if k in params})
    canon = {k: _canon(v) for k, v in sorted(params.items()) if k not in NOT_PACKING}
    digest = hashlib.sha1(json.dumps([engine, canon]).encode()).hexdigest()[:16]
    return f"{engine}-{digest}", canon


def packed_restart(variables, engine="liggghts"):
    """The shared packing's restart file for these parameters, or None."""
    root = os.environ.get("FRICTION_PACKINGS")
    if not root:
        return None
    key, _ = packing_key(variables, engine)
    path = os.path.join(root, key, "packed.restart")
    return path if os.path.exists(path) else None


def packed_head(restart, key, engine="liggghts"):
    """What replaces `include .../shear_pack.lmp` when the packing is read from `restart`."""
    return PACKED_HEAD[engine].format(restart=restart) + PACKED_TAIL.format(key=key)


def use_packing(script, variables, exe):
    """`script` with its packing stage replaced by the shared packing, if there is one."""
    engine = engine_of(exe)
    include = PACK_INCLUDE[engine]
    if include not in script or PARAMS_INCLUDE not in script.split(include)[0]:
        return script
    restart = packed_restart(variables, engine)
    if restart is None:
        return script
    print(f"harness: packing from {restart}", flush=True)
    return script.replace(include, packed_head(restart, packing_key(variables, engine)[0], engine), 1)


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


def write_stl(path, name, facets):
    """An ASCII STL of `facets`, (normal, (p0, p1, p2)) each."""
    fmt = lambda p: " ".join(f"{x:.17g}" for x in p)  # noqa: E731
    with open(path, "w") as f:
        f.write(f"solid {name}\n")
        for n, tri in facets:
            f.write(f"  facet normal {fmt(n)}\n    outer loop\n")
            for p in tri:
                f.write(f"      vertex {fmt(p)}\n")
            f.write("    endloop\n  endfacet\n")
        f.write(f"endsolid {name}\n")


def plate_stl(path, half, normal=(0.0, 0.0, 1.0), t1=(1.0, 0.0, 0.0)):
    """A square plate of side 2 half in the plane through the origin normal to
    `normal` (unit), its edges along t1 (unit, in the plane) and normal x t1:
    two triangles sharing the diagonal through the origin."""
    n = normal
    t2 = (n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0])
    corner = lambda a, b: tuple(half * (a * t1[k] + b * t2[k]) for k in range(3))  # noqa: E731
    c = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)]
    write_stl(path, "plate", [(n, (c[0], c[1], c[2])), (n, (c[0], c[2], c[3]))])


def diss(name, std=False):
    """c_ID index of a compute dissipation column: diss("nc") -> 22."""
    return columns.diss_index(name, std)


def wall(key):
    """A fix pressure/wall column of the fix `walls` by key, as a script names it: f_walls[n] of key gap."""
    return f"f_walls[{columns.wall_index(key)}]"


# A sheared packing of inputs/in.shear written to base.restart (the starting
# state of the restart-based tests and benchmarks).
PREPARE = """
include ${inputs}/shear_params.lmp
include ${inputs}/shear_pack.lmp
include ${inputs}/shear_start.lmp
run ${nshear}
variable prepared_gap equal f_walls[${col_wall_gap}]
print "prepared Vw ${Vw} dt ${dt} gap $(v_prepared_gap) lx $(lx)"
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
