"""compute dissipation on one grain and one `fix wall/gran` wall, against
LIGGGHTS' own force on the grain and the energy LIGGGHTS' integration loses.

    test_wall_contacts.py [--np N] MODEL WALL [PAIR_OPTIONS WALL_OPTIONS [COMPUTE_OPTIONS]]

--np N: every run on N MPI ranks (default 1; the grain is on one of them, the
wall fix and its model on each).

MODEL: hertz, hertz/stiffness, hooke or hooke/stiffness (fix wall/gran model MODEL tangential history,
tangential damping on, the pair style the same); WALL: primitive (a zplane,
its keyword `shear` for the moving wall) or mesh (a flat plate of two
triangles written here, tilted so that its normal has three components; the
grain meets it on the triangles' shared edge, where LIGGGHTS handles one
contact for the two coplanar triangles; fix move/mesh for the moving wall).

- Forces: an oblique collision with the wall (the grain spins up), sampled at
  each of its contact steps by a compute created for that step alone: the
  compute's wg_fx, wg_fy, wg_fz (the wall contact's force, re-evaluated) must
  equal LIGGGHTS' fx[1], fy[1], fz[1] of the same step (the grain touches
  nothing else) to 1e-12 relative, in sticking and in sliding steps (both must
  occur).
- Energy: the grain bouncing on the wall (head-on) and sliding on it (oblique,
  sliding, and sticking then sliding), sampled at every step: the integral of
  the wall contact's work (wg_diss + wg_stick_power) equals the kinetic
  energy (translation and rotation, LIGGGHTS' compute ke and erotate/sphere)
  lost, within 0.5 % head-on and 0.1 % oblique (the tolerances of
  test_dissipation_collision), and the grain leaves the wall (wg_elastic 0).
- Moving wall: a grain at rest in the wall's plane dropped onto a wall that
  moves along it: the kinetic energy gained equals the integral of the power
  the wall puts in (wg_power_in, > 10 % of the kinetic energy here) minus the
  contact's work, within 0.1 %.
"""
import math
import os
import sys
import tempfile

import harness

ARGS = sys.argv[1:]
NP = 1
if ARGS[:1] == ["--np"]:
    NP, ARGS = int(ARGS[1]), ARGS[2:]
sys.argv[1:] = ARGS
MODEL = sys.argv[1]
WALL = sys.argv[2]
# the pair style's and the wall's own contact settings (e.g. "tangential_damping off"; "-": none), which may
# differ: the compute reads each one's from its model (before, it applied its own keywords to every wall)
PAIR_OPTS = sys.argv[3].replace("-", "") if len(sys.argv) > 3 else ""
WALL_OPTS = sys.argv[4].replace("-", "") if len(sys.argv) > 4 else ""
COMPUTE_OPTS = sys.argv[5] if len(sys.argv) > 5 else ""  # the compute's keywords (inputs/in.shear's way)
D_GRAIN, RHO = 0.001, 2500.0
NAME = f"{WALL} wall, model {MODEL}" + (f", {NP} ranks" if NP > 1 else "") + (f", pair '{PAIR_OPTS}'" if PAIR_OPTS else "") + \
    (f", wall '{WALL_OPTS}'" if WALL_OPTS else "")
MASS = RHO * math.pi / 6 * D_GRAIN ** 3
MATERIAL = {
    "hertz": """fix m1 all property/global youngsModulus peratomtype 5e7 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
""",
    "hooke": """fix m1 all property/global youngsModulus peratomtype 5e7 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix m5 all property/global characteristicVelocity scalar 0.5
""",
    "hooke/stiffness": """fix m1 all property/global kn peratomtypepair 2 2000 2000 2000 2000
fix m2 all property/global kt peratomtypepair 2 600 600 600 600
fix m3 all property/global gamman peratomtypepair 2 3e4 3e4 3e4 3e4
fix m4 all property/global gammat peratomtypepair 2 1e4 1e4 1e4 1e4
fix m5 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
""",
    "hertz/stiffness": """fix m1 all property/global kn peratomtypepair 2 1e9 1e9 1e9 1e9
fix m2 all property/global kt peratomtypepair 2 5e8 5e8 5e8 5e8
fix m3 all property/global gamman peratomtypepair 2 3e8 3e8 3e8 3e8
fix m4 all property/global gammat peratomtypepair 2 1e8 1e8 1e8 1e8
fix m5 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
""",
}[MODEL]
# The wall's unit normal and two tangents (t1, t2 = n x t1)
if WALL == "mesh":
    N = (0.36, 0.48, 0.8)
    t = (0.8, 0.0, -0.36)
else:
    N = (0.0, 0.0, 1.0)
    t = (1.0, 0.0, 0.0)
T1 = tuple(c / math.sqrt(sum(x * x for x in t)) for c in t)
T2 = (N[1] * T1[2] - N[2] * T1[1], N[2] * T1[0] - N[0] * T1[2], N[0] * T1[1] - N[1] * T1[0])


def wall_fix(moving):
    """The wall/gran fix; `moving`: its velocity along T1 [m/s], or 0."""
    law = f"model {MODEL} tangential history"
    opts = f" {WALL_OPTS}" if WALL_OPTS else ""  # the wall's settings come last (after its geometry)
    if WALL == "primitive":
        return f"fix wall all wall/gran {law} primitive type 2 zplane 0.0" + (f" shear x {moving}" if moving else "") + \
            opts + "\n"
    s = f"fix plate all mesh/surface file {os.path.join(WORK, 'plate.stl')} type 2\n"
    s += f"fix wall all wall/gran {law} mesh n_meshes 1 meshes plate{opts}\n"
    if moving:
        s += f"fix belt all move/mesh mesh plate linear {moving * T1[0]!r} {moving * T1[1]!r} {moving * T1[2]!r}\n"
    return s


HEAD = """
units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 2 box
create_atoms 1 single ${x} ${y} ${z} units box
set atom 1 diameter 0.001 density 2500
velocity all set ${vx} ${vy} ${vz} units box
{material}pair_style gran model {model} tangential history {pair_opts}
pair_coeff * *
timestep ${dt}
neighbor 0.0005 bin
neigh_modify delay 0
{wall}fix integ all nve/sphere
"""


def contact_time(v):
    """Elastic contact time of the grain on the wall at impact speed v [s]
    (R* = the grain's radius, m* = its mass)."""
    k_stiff = 2000.0 if MODEL == "hooke/stiffness" else 1e9
    return harness.elastic_contact_time(MODEL, MASS, D_GRAIN / 2, v, 5e7 / (2 * (1 - 0.3 ** 2)), k_stiff, 0.5)


def setup(vn, vt, vz, gap, v_along=0.0):
    """The grain `gap` from the wall along N, approaching at vn, sliding at vt
    along T1 (plus v_along) and vz along T2."""
    dist = D_GRAIN / 2 + gap
    v = [-vn * N[k] + (vt + v_along) * T1[k] + vz * T2[k] for k in range(3)]
    return dict(x=dist * N[0], y=dist * N[1], z=dist * N[2], vx=v[0], vy=v[1], vz=v[2])


def script(body, moving=0.0):
    return (HEAD.replace("{material}", MATERIAL).replace("{model}", MODEL).replace("{pair_opts}", PAIR_OPTS)
            .replace("{wall}", wall_fix(moving)) +
            body)


WORK = harness.tmpdir(prefix="walls-")
harness.plate_stl(os.path.join(WORK, "plate.stl"), 0.005, N, T1)
checks = harness.Checks(f"test_wall_contacts {NAME}")
D = harness.diss

# ---- forces, one compute per step of a collision
T_C = contact_time(0.5)
COLS = "step fx fy fz wfx wfy wfz slide wnc nc".split()


def force_rows(label, vn, vt, vz):
    """The steps of a collision, each sampled by a compute of its own: LIGGGHTS'
    f of the grain and the compute's wg_f*, wg_sliding_fraction, wg_nc, nc."""
    body = ["variable fx1 equal fx[1]", "variable fy1 equal fy[1]", "variable fz1 equal fz[1]", "thermo 1"]
    for k in range(75):
        body += [f"compute d{k} all dissipation every 1 start $(step+1) {COMPUTE_OPTS}",
                 f"thermo_style custom step v_fx1 v_fy1 v_fz1 c_d{k}[{D('wg_fx')}] c_d{k}[{D('wg_fy')}] "
                 f"c_d{k}[{D('wg_fz')}] c_d{k}[{D('wg_sliding_fraction')}] c_d{k}[{D('wg_nc')}] c_d{k}[{D('nc')}]",
                 "thermo_modify format float %.17g", "run 1", f"uncompute d{k}"]
    res = harness.run(script("\n".join(body) + "\n"), variables=dict(setup(vn, vt, vz, 0.0), dt=T_C / 60),
                      np=NP, workdir=tempfile.mkdtemp(dir=WORK), timeout=900)
    if not checks.check(res.returncode == 0, f"{NAME} {label}: force runs ({res.errors()[:2] or res.output[-500:]})"):
        checks.done()
    checks.check("are not counted" not in res.output, f"{NAME}: no WARNING that the wall's contacts are not counted")
    rows = [{c: t[c][-1] for c in COLS} for t in res.runs(COLS) if len(t.get("step", [])) >= 2]
    checks.check(all(r["nc"] == 0 for r in rows), f"{NAME} {label}: no pair contact counted (the grain touches "
                                                  f"only the wall)")
    return [r for r in rows if r["wnc"] > 0]


def worst_force_error(rows):
    """Largest |wg_f - f| / |f| over the rows, and that row; where LIGGGHTS' f is
    exactly 0 (limitForce clips the end of a contact), relative to the largest
    |f| of the rows."""
    worst, row = 0.0, None
    norm = lambda r: math.sqrt(r["fx"] ** 2 + r["fy"] ** 2 + r["fz"] ** 2)  # noqa: E731
    scale = max((norm(r) for r in rows), default=0.0)
    for r in rows:
        err = max(abs(r["w" + c] - r[c]) for c in ("fx", "fy", "fz")) / (norm(r) or scale)
        if err >= worst:
            worst, row = err, r
    return worst, row


rows = force_rows("oblique", 0.5, 0.35, 0.1)
errors = {}
for kind, pick in (("sticking", lambda r: r["slide"] == 0), ("sliding", lambda r: r["slide"] == 1)):
    chosen = [r for r in rows if pick(r) and r["wnc"] == 1]
    errors[kind], row = worst_force_error(chosen)
    print(f"{NAME} oblique: {len(chosen)} {kind} steps in contact, largest force difference against LIGGGHTS "
          f"(relative to |f|) {errors[kind]:.2e}; worst step", {k: f"{v:.17g}" for k, v in (row or {}).items()})
    checks.check(len(chosen) >= 3, f"{NAME} oblique: the collision has {kind} steps ({len(chosen)})")
checks.check(max(errors.values()) < 1e-12,
             f"{NAME} oblique: wall contact force = LIGGGHTS' f of the grain to {max(errors.values()):.1e} (< 1e-12)")
if WALL == "mesh":
    # head-on onto the triangles' shared edge: LIGGGHTS handles the contact on
    # both triangles in some steps (it merges coplanar neighbours' face
    # contacts only); the compute counts what LIGGGHTS applies
    rows = force_rows("head-on on the shared edge", 0.5, 0.0, 0.0)
    two = [r for r in rows if r["wnc"] == 2]
    err, row = worst_force_error(rows)
    print(f"{NAME} head-on on the shared edge: {len(rows)} steps in contact, {len(two)} of them with a contact on "
          f"each triangle; largest force difference against LIGGGHTS {err:.2e}")
    checks.check(len(two) >= 3 and err < 1e-12,
                 f"{NAME} head-on on the shared edge: force = LIGGGHTS' to {err:.1e} (< 1e-12), also in the "
                 f"{len(two)} steps with two contacts")

# ---- energy closure of whole collisions
ENERGY = harness.energy_window(["wg_diss", "wg_stick_power", "wg_sliding_fraction", "wg_nc", "wg_gs_act_sum",
                                "wg_power_in", "samples", "last_wg_elastic", "nc"], COMPUTE_OPTS)
ECOLS = "step etot diss stick slide nc gs power samples elastic pair_nc".split()


def collide(vn, vt, dt_fraction, moving=0.0):
    dt = contact_time(vn) / dt_fraction
    n = int(round(3 * contact_time(vn) / dt))  # contact, then free flight
    variables = dict(setup(vn, vt, 0.0, 0.2 * vn * contact_time(vn)), dt=dt, nsteps=n)
    res = harness.run(script(ENERGY, moving), variables=variables, np=NP, workdir=tempfile.mkdtemp(dir=WORK),
                      timeout=600)
    if res.returncode != 0:
        return None, res
    t = res.runs(ECOLS)[0]
    samples = t["samples"][-1]
    gained = t["etot"][-1] - t["etot"][0]
    work = (t["diss"][-1] + t["stick"][-1]) * samples * dt
    power = t["power"][-1] * samples * dt
    # wg_sliding_fraction is the mean over the samples with a wall contact (NaN in the others)
    return dict(gained=gained, work=work, power=power, e0=t["etot"][0], contact=t["nc"][-1] * samples,
                sliding=t["slide"][-1] * t["nc"][-1] * samples, gs=t["gs"][-1] * samples * dt,
                elastic=t["elastic"][-1], pair_nc=t["pair_nc"][-1]), res


for label, vn, vt, tol in (("head-on", 0.5, 0.0, 5e-3), ("oblique sliding", 0.5, 2.0, 1e-3),
                           ("oblique sticking and sliding", 0.5, 0.3, 1e-3)):
    r, res = collide(vn, vt, 100)
    if not checks.check(r is not None, f"{NAME} {label}: run ({res.errors()[:2]})"):
        continue
    lost = -r["gained"]
    err = r["work"] / lost - 1
    print(f"{NAME} {label}: KE lost {lost:.6e} J ({lost / r['e0']:.2%}), integral of the wall contact's work "
          f"{r['work']:.6e} J (sliding {r['gs']:.3e} J), error {err:+.2e}; {r['sliding']:.0f} of "
          f"{r['contact']:.0f} contact steps sliding")
    checks.check(r["contact"] >= 50, f"{NAME} {label}: >= 50 steps in contact ({r['contact']:.0f})")
    checks.check(abs(err) < tol, f"{NAME} {label}: |integral / KE lost - 1| = {abs(err):.2e} < {tol}")
    checks.check(r["elastic"] == 0.0 and r["power"] == 0.0 and r["pair_nc"] == 0,
                 f"{NAME} {label}: the grain left the wall (wg_elastic {r['elastic']}), a wall at rest puts in no "
                 f"power ({r['power']}), no pair contact")
    if vt >= 2.0:
        checks.check(r["sliding"] > r["contact"] / 2 and r["gs"] > 0, f"{NAME} {label}: the contact slides")
    elif vt > 0 and not (PAIR_OPTS or WALL_OPTS):  # (the scenario is chosen for the default settings)
        checks.check(0 < r["sliding"] < r["contact"] / 2, f"{NAME} {label}: the contact sticks and slides")

# ---- a moving wall: the grain, at rest along the wall, is dragged by it
V_WALL = 0.4
r, res = collide(0.5, 0.0, 100, moving=V_WALL)
if checks.check(r is not None, f"{NAME} moving wall: run ({res.errors()[:2]})"):
    err = (r["power"] - r["work"]) / r["gained"] - 1
    print(f"{NAME}, wall moving at {V_WALL} m/s along it: KE gained {r['gained']:+.6e} J = wall power input "
          f"{r['power']:.6e} J - contact work {r['work']:.6e} J (error {err:+.2e}); {r['sliding']:.0f} of "
          f"{r['contact']:.0f} contact steps sliding")
    checks.check(r["contact"] >= 50 and r["power"] > 0.1 * abs(r["gained"]) and r["sliding"] > 0,
                 f"{NAME} moving wall: the wall drags the grain (power input {r['power']:.2e} J)")
    checks.check(abs(err) < 1e-3, f"{NAME} moving wall: |(power input - work) / KE gained - 1| = {abs(err):.2e} "
                                  f"< 1e-3")
checks.done()
