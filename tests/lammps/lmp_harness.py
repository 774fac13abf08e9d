"""The LAMMPS tests' side of tests/liggghts/harness.py: the same runner and
parsers, with lammps-friction (FRICTION_LAMMPS_EXE) as the program, and the
tiny LAMMPS cells the tests share."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "liggghts"))
import cells  # noqa: E402
import harness  # noqa: E402
from harness import Checks, block_mean_error, diss, wall  # noqa: E402,F401
from friction import engine as friction_env  # noqa: E402  (harness put python/ on the path)

LAMMPS = friction_env.LAMMPS_EXE
CHECK = friction_env.LAMMPS_CHECK  # lammps-friction plus fix dissipation/forcecheck
LIGGGHTS = friction_env.EXE


def run(script, np=1, variables=None, workdir=None, timeout=600, exe=None):
    """harness.run with lammps-friction (or `exe`)."""
    return harness.run(script, np=np, variables=variables, workdir=workdir, timeout=timeout, exe=exe or LAMMPS)


def run_many(jobs, workers=None):
    """harness.run_many with lammps-friction as the default program."""
    return harness.run_many([dict(job, exe=job.get("exe") or LAMMPS) for job in jobs], workers)


def contact_law(damping=False, limit_damping=False, kn=1e9, kt=5e8, gamman=1e8, mu=0.3):
    """pair_style gran/hertz/history: gammat NULL (= gamman/2) with dampflag 1, or dampflag 0."""
    return (f"pair_style gran/hertz/history {kn} {kt} {gamman} NULL {mu} {1 if damping else 0}"
            f"{' limit_damping' if limit_damping else ''}\npair_coeff * *\n")


def lattice_script(newton="off", law=None, walls_fix="fix walls all pressure/wall bottom bot top top pressure 1000",
                   extra="", integrate_group="flow", steps=100, spacing=0.00105, velocities="", boundary="p f p"):
    """The LAMMPS twin of harness.lattice_script: a simple-cubic lattice of
    equal grains, walls = bottom and top rows; runs in a second."""
    return f"""
units si
atom_style sphere
atom_modify map array
boundary {boundary}
newton {newton}
comm_modify vel yes
region box block 0 0.0063 -0.001 0.014 0 0.0063 units box
create_box 1 box
lattice sc {spacing}
region fill block 0 0.0063 0 0.0085 0 0.0063 units box
create_atoms 1 region fill
set group all diameter 0.001
set group all density 2500
{contact_law() if law is None else law}timestep 2e-7
{harness.LATTICE_GROUPS}{velocities}
fix integ {integrate_group} nve/sphere
{walls_fix}
{extra}
thermo 50
run {steps}
"""


# Random translational and spin velocities of the flowing grains (v ~ 0.3 m/s,
# spin ~ 300 rad/s): contacts that stick and contacts that slide.
RANDOM_VELOCITIES = """velocity flow create 1.5e16 4928459 dist gaussian
variable wx atom random(-300,300,7919)
variable wy atom random(-300,300,7927)
variable wz atom random(-300,300,7933)
set group flow omega v_wx v_wy v_wz
"""


# LAMMPS 20210929's write_restart takes the contact history of pairs with a
# ghost partner from the neighbour list of the last build, indexed by ghosts
# that write_restart itself has just rebuilt: when atoms moved since that
# build, some pairs come back with another pair's history (and the state read
# then depends on the rank count). `run 0` right before write_restart (a fresh
# neighbour list, nothing moved) makes the file exact.
WRITE_RESTART = "run 0  # LAMMPS: a fresh neighbour list for write_restart's contact history\nwrite_restart"

# A sheared packing of inputs/lammps/in.shear written to base.restart (the
# twin of harness.PREPARE) and the head of a script that continues from it.
PREPARE = harness.PREPARE.replace("${inputs}/shear_pack.lmp", "${inputs}/lammps/shear_pack.lmp").replace(
    "write_restart", WRITE_RESTART)
CONTINUE_HEAD = harness.CONTINUE_HEAD.replace("${{inputs}}/shear_restart.lmp", "${{inputs}}/lammps/shear_restart.lmp")
# The small cell of the shear tests (as tests/liggghts/test_dissipation_shear.py's).
CELL = dict(cells.SHEAR, I=0.1, strain=2.0)


def prepare(variables, np=1, timeout=900):
    """Runs PREPARE on LAMMPS; returns (result, printed values Vw dt gap lx, restart path)."""
    res = run(PREPARE, np=np, variables=variables, timeout=timeout)
    values = res.printed("prepared") if res.returncode == 0 else {}
    return res, values, os.path.join(res.workdir, "base.restart")


def jkr_loading_energy(a, reff, estar, w):
    """JKR's energy along its loading curve, int F d(delta) up to a constant,
    at contact radius a (the closed form the jkr tests take as truth):
    delta(a) = a^2/R - 2 sqrt(pi w a / E*), F(a) = 4 E* a^3/(3R) - 4 sqrt(pi w E*) a^3/2."""
    A, B, C = 4 * estar / (3 * reff), 4 * math.sqrt(math.pi * w * estar), 2 * math.sqrt(math.pi * w / estar)
    return 2 * A / (5 * reff) * a ** 5 - (2 / 7) * (A * C / 2 + 2 * B / reff) * a ** 3.5 + B * C / 4 * a * a
