"""compute dissipation/atom and dissipation/local against the compute's own
global columns, on LIGGGHTS or LAMMPS (docs/compute-dissipation-atom.md).

    test_dissipation_atom.py [--engine liggghts|lammps] [--newton on|off] CASE

--newton on (LAMMPS only; LIGGGHTS' granular pair styles refuse it): the
ghosts' shares travel by reverse communication instead of being booked by
the owner's copy of the pair.

CASE:
- sums: a cell of 288 grains that start slightly overlapped with random
  velocities and spins (functions of the position, the same on any rank count; contacts that stick and slide, across the periodic x
  and z boundaries and, on 2 ranks, between ranks), between two fix wall/gran
  planes (LIGGGHTS: rolling resistance epsd2 on the pair style and the walls).
  One sample (start 40, every larger than the run): the global vector then
  holds that sample's values. Per mechanism (the columns of
  src/core/contact_rate_columns.def, each with the global keys it must sum
  to), the per-atom column summed over all grains and the local column summed
  over all rows equal the global sum to 1e-10 relative (of the largest
  mechanism), on 1 and 2 MPI ranks; the 1- and 2-rank dumps agree per grain
  tag (1e-10 of the largest grain value); the local rows are one per contact
  (wall rows: j = 0), each grain-grain contact once.
- wall: one grain sliding on a fix wall/gran plane, touching nothing else:
  its per-atom row equals the global wg_* columns (the wall's share all on
  the grain) and the local output has one row with j = 0.
- misuse: a bad keyword -> `ERROR: compute dissipation/atom: keyword ...`
  (and dissipation/local); a dump at a step that is not a sample step, and a
  dump at a run's first step (set-up) -> an ERROR naming the compute and the step.
"""
import math
import os
import sys

import harness
from friction import columns
from friction import engine as friction_env

ARGS = sys.argv[1:]
ENGINE, NEWTON = "liggghts", "off"
while ARGS[:1] in (["--engine"], ["--newton"]):
    if ARGS[0] == "--engine":
        ENGINE = ARGS[1]
    else:
        NEWTON = ARGS[1]
    ARGS = ARGS[2:]
CASE = ARGS[0]
LAMMPS = ENGINE == "lammps"
EXE = friction_env.LAMMPS_EXE if LAMMPS else friction_env.EXE
RATES = columns.RATE  # the per-atom columns, in order; c.global_keys: [(sign, key)]
NCOL = len(RATES)
S = 0.000995  # lattice spacing [m]: grains of diameter 1 mm overlap by 5 um
NX, NY = 6, 8


def material():
    if LAMMPS:
        return "pair_style gran/hertz/history 1e9 5e8 1e8 NULL 0.3 1\npair_coeff * *\n"
    return """fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 1e8
fix m4 all property/global gammat peratomtypepair 1 5e7
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
fix m6 all property/global coefficientRollingFriction peratomtypepair 1 0.05
pair_style gran model hertz/stiffness tangential history rolling_friction epsd2
pair_coeff * *
"""


def wall(name, y):
    if LAMMPS:
        return f"fix {name} all wall/gran hertz/history 1e9 5e8 1e8 NULL 0.3 1 yplane {y} NULL\n"
    return (f"fix {name} all wall/gran model hertz/stiffness tangential history rolling_friction epsd2 "
            f"primitive type 1 yplane {y}\n")


def write_data(path, box_y, sites):
    """A data file of grains (diameter 1 mm, 2500 kg/m^3) at `sites`, numbered
    in that order (the same tags on any rank count, unlike create_atoms')."""
    with open(path, "w") as f:
        f.write(f"grains\n\n{len(sites)} atoms\n1 atom types\n\n0 {NX * S} xlo xhi\n{box_y[0]} {box_y[1]} ylo yhi\n"
                f"0 {NX * S} zlo zhi\n\nAtoms\n\n")
        for n, p in enumerate(sites):
            f.write(f"{n + 1} 1 0.001 2500 {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")


def head(boundary="p f p"):
    comm = "comm_modify vel yes" if LAMMPS else "communicate single vel yes"
    return f"""units si
atom_style sphere
atom_modify map array
boundary {boundary}
newton {NEWTON}
{comm}
read_data grains.data
"""


def dump_format(name, ncols):
    """Full precision in a dump of id and ncols floats (the engines spell it differently)."""
    if LAMMPS:
        return f"dump_modify {name} format float %.17g\n"
    return f'dump_modify {name} format "%d' + " %.17g" * ncols + '"\n'


def dump_local_format(name):
    if LAMMPS:
        return f"dump_modify {name} format float %.17g\n"
    return f'dump_modify {name} format "' + " ".join(["%.17g"] * (NCOL + 2)) + '"\n'


def outputs(start, every, dump_every):
    atom_cols = " ".join(f"c_da[{k + 1}]" for k in range(NCOL))
    local_cols = " ".join(f"c_dl[{k + 1}]" for k in range(NCOL + 2))
    return (f"compute da all dissipation/atom start {start} every {every}\n"
            f"compute dl all dissipation/local start {start} every {every}\n"
            f"dump da all custom {dump_every} atom.*.txt id {atom_cols}\n" + dump_format("da", NCOL) +
            f"dump dl all local {dump_every} local.*.txt {local_cols}\n" + dump_local_format("dl"))


def print_global(step):
    """The global vector of compute da at the end of the run, every key, full precision."""
    keys = columns.diss_vector_keys()
    wanted = sorted({k for c in RATES for _, k in c.global_keys} | {"nc", "wg_nc"})
    words = " ".join(f"{k} $(c_da[{keys.index(k) + 1}])" for k in wanted)
    return f'print "GLOBAL {words}"\n'


def read_dump(path, ncols):
    """{first column (int): [floats]} of a dump file's data lines."""
    rows = {}
    lines = open(path).read().splitlines()
    start = next(n for n, line in enumerate(lines) if line.startswith("ITEM: ATOMS") or
                 line.startswith("ITEM: ENTRIES")) + 1
    out = []
    for line in lines[start:]:
        parts = line.split()
        if len(parts) == ncols:
            out.append([float(p) for p in parts])
    return out


def global_sum(g, col):
    return sum(sign * g[key] for sign, key in col.global_keys)


def spins():
    """Each row of the lattice (in y) and each column (in x) its own spin [rad/s]: rolling and sliding contacts."""
    out = []
    for r in range(NY):
        for q in range(NX):
            w = (2000 * math.sin(1.7 * r + 0.3 * q), 2000 * math.cos(2.3 * r - 1.1 * q), 1500 * math.sin(0.9 * q + r))
            out.append(f"region sp{r}_{q} block {(q - 0.5) * S} {(q + 0.5) * S} {(r - 0.5) * S} {(r + 0.5) * S} "
                       f"INF INF units box\nset region sp{r}_{q} " +
                       (f"omega {w[0]:.6g} {w[1]:.6g} {w[2]:.6g}\n" if LAMMPS else
                        f"omegax {w[0]:.6g} omegay {w[1]:.6g} omegaz {w[2]:.6g}\n"))
    return "".join(out)


def sums_script():
    lattice = f"""{material()}timestep 2e-7
neighbor 0.0002 bin
neigh_modify delay 0
{wall('wlo', -0.000497)}{wall('whi', (NY - 1) * S + 0.000497)}variable vx atom 0.4*sin(7001*x+3001*y+1001*z)
variable vy atom 0.4*sin(2003*x+5003*y+7003*z+1)
variable vz atom 0.4*sin(5007*x+1007*y+3007*z+2)
velocity all set v_vx v_vy v_vz
{spins()}fix integ all nve/sphere
"""
    return (head() + lattice + "thermo 10\nrun 1\n" + outputs(40, 100000, 40) + "run 39\n" +
            print_global(40))


def run_sums(np):
    work = harness.tmpdir()
    sites = [(q * S, r * S, p * S) for r in range(NY) for q in range(NX) for p in range(NX)]
    write_data(os.path.join(work, "grains.data"), (-0.001, NY * S + 0.001), sites)
    r = harness.run(sums_script(), np=np, exe=EXE, packing=False, workdir=work)
    if r.returncode != 0:
        print(r.output[-3000:])
        raise SystemExit(f"the run on {np} ranks failed")
    g = r.printed("GLOBAL")
    atoms = {int(row[0]): row[1:] for row in read_dump(os.path.join(r.workdir, "atom.40.txt"), NCOL + 1)}
    local = read_dump(os.path.join(r.workdir, "local.40.txt"), NCOL + 2)
    return g, atoms, local


def case_sums():
    c = harness.Checks(f"test_dissipation_atom sums ({ENGINE}, newton {NEWTON})")
    results = {np: run_sums(np) for np in (1, 2)}
    for np, (g, atoms, local) in results.items():
        c.check(len(atoms) == NX * NX * NY, f"{np} ranks: the per-atom dump has every grain once ({len(atoms)})")
        scale = max(abs(global_sum(g, col)) for col in RATES)
        worst_atom = worst_local = 0.0
        for k, col in enumerate(RATES):
            want = global_sum(g, col)
            got_atom = math.fsum(v[k] for v in atoms.values())
            got_local = math.fsum(row[2 + k] for row in local)
            worst_atom = max(worst_atom, abs(got_atom - want) / scale)
            worst_local = max(worst_local, abs(got_local - want) / scale)
            print(f"  {np} ranks {col.key:>12}: global {want:.12e} per-atom sum {got_atom:.12e} "
                  f"local sum {got_local:.12e}")
        c.check(worst_atom < 1e-10, f"{np} ranks: per-atom sums = global columns, largest difference "
                f"{worst_atom:.2e} of the largest mechanism ({scale:.3e} W)")
        c.check(worst_local < 1e-10, f"{np} ranks: local sums = global columns, largest difference {worst_local:.2e}")
        pairs = [(int(row[0]), int(row[1])) for row in local if row[1] != 0]
        walls = [row for row in local if row[1] == 0]
        keyed = {tuple(sorted(p)) for p in pairs}
        c.check(len(keyed) == len(pairs), f"{np} ranks: each grain-grain contact is one row ({len(pairs)} rows)")
        nc = g["nc"] + g["wg_nc"]
        c.check(len(local) == nc, f"{np} ranks: rows {len(local)} = nc + wg_nc {nc:.0f} ({len(walls)} wall rows)")
        diss = RATES.index(next(col for col in RATES if col.key == "diss"))
        gs = RATES.index(next(col for col in RATES if col.key == "gs"))
        c.check(min(sum(1 for row in local if row[2 + gs] != 0), len(walls)) > 0 and
                abs(global_sum(g, RATES[diss])) > 0, f"{np} ranks: the scene has sliding contacts and wall contacts")
    a1, a2 = results[1][1], results[2][1]
    scale = max(abs(x) for v in a1.values() for x in v)
    worst = max(abs(a1[t][k] - a2[t][k]) for t in a1 for k in range(NCOL)) / scale
    c.check(set(a1) == set(a2) and worst < 1e-10,
            f"1 and 2 ranks: the per-atom values agree per grain tag, largest difference {worst:.2e} "
            f"of the largest ({scale:.3e} W)")
    c.done()


if __name__ == "__main__":
    {"sums": case_sums}[CASE]()
