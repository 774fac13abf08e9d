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
RATES_KEYS = columns.RATE_KEYS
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


def outputs(start, every, dump_every, group="all"):
    atom_cols = " ".join(f"c_da[{k + 1}]" for k in range(NCOL))
    local_cols = " ".join(f"c_dl[{k + 1}]" for k in range(NCOL + 2))
    return (f"compute da {group} dissipation/atom start {start} every {every}\n"
            f"compute dl {group} dissipation/local start {start} every {every}\n"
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


# The grains of rows 1 .. NY - 2 (y from 0.5 S to (NY - 1.5) S): a group whose
# contacts with the other grains count, half on each grain of the pair.
FLOW = f"region inner block INF INF {0.5 * S} {(NY - 1.5) * S} INF INF units box\ngroup flow region inner\n"


def sums_script(group="all"):
    lattice = f"""{material()}timestep 2e-7
neighbor 0.0002 bin
neigh_modify delay 0
{wall('wlo', -0.000497)}{wall('whi', (NY - 1) * S + 0.000497)}variable vx atom 0.4*sin(7001*x+3001*y+1001*z)
variable vy atom 0.4*sin(2003*x+5003*y+7003*z+1)
variable vz atom 0.4*sin(5007*x+1007*y+3007*z+2)
velocity all set v_vx v_vy v_vz
{spins()}fix integ all nve/sphere
"""
    return (head() + lattice + FLOW + "thermo 10\nrun 1\n" + outputs(40, 100000, 40, group) + "run 39\n" +
            print_global(40))


SITES = [(q * S, r * S, p * S) for r in range(NY) for q in range(NX) for p in range(NX)]  # tag n + 1: SITES[n]


def run_sums(np, group="all"):
    work = harness.tmpdir()
    write_data(os.path.join(work, "grains.data"), (-0.001, NY * S + 0.001), SITES)
    r = harness.run(sums_script(group), np=np, exe=EXE, packing=False, workdir=work)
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
    # a group that is not all the grains: its contacts with the others count, half on each
    g, atoms, local = run_sums(1, "flow")
    in_flow = {n + 1 for n, p in enumerate(SITES) if 0.5 * S < p[1] < (NY - 1.5) * S}
    worst = max(abs(math.fsum(v[k] for v in atoms.values()) - global_sum(g, col)) for k, col in enumerate(RATES))
    scale = max(abs(global_sum(g, col)) for col in RATES)
    c.check(worst < 1e-10 * scale, f"group flow: per-atom sums over all grains = global columns ({worst / scale:.2e})")
    partners = {int(row[1]) for row in local if int(row[0]) in in_flow} | \
        {int(row[0]) for row in local if row[1] != 0 and int(row[1]) in in_flow}
    outside = [t for t in atoms if t not in in_flow]
    work_k = RATES_KEYS.index("work")
    booked = [t for t in outside if atoms[t][work_k] != 0.0]
    c.check(set(booked) == partners - in_flow - {0} and booked and
            all(row[1] != 0 and (int(row[0]) in in_flow or int(row[1]) in in_flow) for row in local
                if not (int(row[0]) in in_flow and int(row[1]) in in_flow)),
            f"group flow: the {len(booked)} grains outside it with values are exactly its contacts' partners; "
            f"no wall row and no contact without a grain of the group")
    a1, a2 = results[1][1], results[2][1]
    scale = max(abs(x) for v in a1.values() for x in v)
    worst = max(abs(a1[t][k] - a2[t][k]) for t in a1 for k in range(NCOL)) / scale
    c.check(set(a1) == set(a2) and worst < 1e-10,
            f"1 and 2 ranks: the per-atom values agree per grain tag, largest difference {worst:.2e} "
            f"of the largest ({scale:.3e} W)")
    c.done()


def one_grain_script(body):
    """One grain 2 um into a fix wall/gran floor (y = 0), sliding along x and
    spinning, under gravity; the pair style is defined but has no pair."""
    return (head() + material() + "timestep 2e-7\nneighbor 0.0002 bin\n" + wall("floor", 0.0) +
            "fix grav all gravity 9.81 vector 0 -1 0\n" +
            "velocity all set 0.3 -0.05 0.1\n" + ("set group all omega 0 0 200\n" if LAMMPS else
                                                 "set group all omegaz 200\n") +
            "fix integ all nve/sphere\nthermo 10\n" + body)


def write_one_grain(work):
    write_data(os.path.join(work, "grains.data"), (-0.001, 0.004), [(0.003, 0.0005 - 2e-6, 0.003)])


def run_one_grain(body):
    work = harness.tmpdir()
    write_one_grain(work)
    return harness.run(one_grain_script(body), np=1, exe=EXE, packing=False, workdir=work)


def case_wall():
    c = harness.Checks(f"test_dissipation_atom wall ({ENGINE})")
    r = run_one_grain("run 1\n" + outputs(20, 100000, 20) + "run 19\n" + print_global(20))
    if not c.check(r.returncode == 0, "the run ends normally"):
        print(r.output[-3000:])
        c.done()
    g = r.printed("GLOBAL")
    atoms = {int(row[0]): row[1:] for row in read_dump(os.path.join(r.workdir, "atom.20.txt"), NCOL + 1)}
    local = read_dump(os.path.join(r.workdir, "local.20.txt"), NCOL + 2)
    c.check(g["nc"] == 0 and g["wg_nc"] == 1, f"one wall contact and no pair contact (nc {g['nc']}, wg_nc {g['wg_nc']})")
    scale = max(abs(global_sum(g, col)) for col in RATES)
    worst = max(abs(atoms[1][k] - global_sum(g, col)) for k, col in enumerate(RATES)) / scale
    for k, col in enumerate(RATES):
        if atoms[1][k] or global_sum(g, col):
            print(f"  {col.key:>12}: grain {atoms[1][k]:.12e}  global {global_sum(g, col):.12e}")
    c.check(worst < 1e-12, f"the grain's row = the wall contact's global wg_* columns, all of it on the grain "
            f"(largest difference {worst:.2e} of {scale:.3e} W)")
    c.check(len(local) == 1 and local[0][0] == 1 and local[0][1] == 0 and
            max(abs(local[0][2 + k] - atoms[1][k]) for k in range(NCOL)) <= 1e-12 * scale,
            f"dissipation/local: one row, i = 1, j = 0 (the wall), the same rates ({len(local)} rows)")
    c.check(atoms[1][RATES_KEYS.index("gs")] > 0 or atoms[1][RATES_KEYS.index("gt")] > 0,
            "the contact dissipates tangentially (it slides or is damped)")
    c.done()


def case_misuse():
    c = harness.Checks(f"test_dissipation_atom misuse ({ENGINE})")
    style = {"da": "dissipation/atom", "dl": "dissipation/local"}

    def expect(body, words, what):
        r = run_one_grain(body)
        errors = r.errors()
        ok = r.returncode != 0 and errors and all(w in errors[0] for w in words)
        c.check(ok, f"{what}: {errors[0] if errors else 'no ERROR (exit ' + str(r.returncode) + ')'}")

    # the columns by name (src/core/contact_rate_columns.def), as a user's inputs/columns.lmp gives them
    GN, DISS = columns.rate_index("gn"), columns.rate_index("diss")
    LI, LJ, LDISS = (columns.local_index(k) for k in ("i", "j", "diss"))
    atom_dump = f"dump d all custom {{n}} atom.*.txt id c_da[{GN}] c_da[{DISS}]\n"
    local_dump = f"dump d all local {{n}} local.*.txt c_dl[{LI}] c_dl[{LJ}] c_dl[{LDISS}]\n"
    expect(f"compute da all {style['da']} every 10 foo 1\nrun 1\n",
           ["ERROR: compute dissipation/atom: keyword 'foo'", "unknown keyword"], "a bad keyword")
    expect(f"compute dl all {style['dl']} every 0\nrun 1\n",
           ["ERROR: compute dissipation/local: keyword 'every'", ">= 1"], "a bad value")
    expect(f"compute da all {style['da']} values foo\nrun 1\n",
           ["ERROR: compute dissipation/atom: keyword 'values'", "'foo'"], "a bad key of values")
    # a dump between the sample steps (every 10; the dump every 5 writes at step 5)
    expect(f"compute da all {style['da']} every 10\nrun 1\n" + atom_dump.format(n=5) + "run 20\n",
           ["ERROR: compute dissipation/atom: da:", "step 5", "not one of its sample steps", "every 10"],
           "dissipation/atom dumped at a step that is not a sample step")
    expect(f"compute dl all {style['dl']} every 10\nrun 1\n" + local_dump.format(n=5) + "run 20\n",
           ["ERROR: compute dissipation/local: dl:", "step 5", "not one of its sample steps"],
           "dissipation/local dumped at a step that is not a sample step")
    # a dump at a run's first step (set-up), which is never sampled
    expect(f"compute da all {style['da']} every 10\n" + atom_dump.format(n=10) + "run 20\n",
           ["ERROR: compute dissipation/atom: da:", "step 0", "the set-up of a run is never sampled"],
           "dissipation/atom dumped at a run's set-up (step 0)")
    # and on its sample steps it runs (a dump every 10 from step 1 on; LIGGGHTS: to VTK too, the docs' example)
    vtk = "" if LAMMPS else f"dump v all custom/vtk 10 post/diss_*.vtk id type x y z radius c_da[{DISS}]\n"
    r = run_one_grain(f"compute da all {style['da']} every 10\nrun 1\n" + atom_dump.format(n=10) + vtk + "run 30\n")
    files = sorted(f for f in os.listdir(r.workdir) if f.startswith("atom."))
    c.check(r.returncode == 0 and files == ["atom.10.txt", "atom.20.txt", "atom.30.txt"],
            f"dumped on its sample steps, the run ends normally ({files})")
    c.check(f"compute dissipation/atom da: per-atom array of {len(columns.RATE_KEYS)} columns" in r.output
            and f"c_da[{DISS}] diss" in r.output, f"the log names each per-atom column (c_da[{DISS}] diss)")
    if not LAMMPS:
        # custom/vtk writes one compute column as a scalar field c_da[diss] (several as one vector field)
        post = os.path.join(r.workdir, "post")
        vtks = sorted(f for f in os.listdir(post) if "bounding" not in f) if os.path.isdir(post) else []
        lines = open(os.path.join(post, "diss_30.vtk")).read().splitlines() if "diss_30.vtk" in vtks else []
        at = [n for n, line in enumerate(lines) if line.startswith(f"c_da[{DISS}] 1 1 double")]
        value = float(lines[at[0] + 1]) if at else math.nan
        want = read_dump(os.path.join(r.workdir, "atom.30.txt"), 3)[0][2]
        c.check(len(vtks) == 3 and abs(value - want) <= 1e-5 * abs(want),  # (the text dump: 6 digits)
                f"dump custom/vtk of the grain's diss (c_da[{DISS}]) at steps 10, 20, 30: {value} W = the dump's {want}")
    c.done()


if __name__ == "__main__":
    {"sums": case_sums, "wall": case_wall, "misuse": case_misuse}[CASE]()
