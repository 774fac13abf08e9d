"""Cohesive collisions (`cohesion sjkr` / `sjkr2`), head-on, with compute
dissipation counting the contact: the cohesion's potential energy is in the
stored energy, so the energy balance closes through the contact.

    test_cohesion.py MODEL TARGET

MODEL: sjkr or sjkr2; TARGET: pair (two grains approaching each other),
primitive (a grain hitting a zplane `fix wall/gran ... cohesion MODEL`) or
mesh (the same on a plate of two triangles).

Two runs of the same collision (relative speed V0, no gravity, hertz,
`tangential history`, tangential_reduce on, cohesionEnergyDensity K):
- undamped (coefficientRestitution 1: LIGGGHTS' gamma_n is 0). The cohesion's
  well, max |U_coh| (the compute's cohesive_energy, per step), is 4-65 times
  the kinetic energy, so a stored energy without it would miss by more than
  KE_0. The total KE + U_el + U_coh (LIGGGHTS' compute ke; the compute's
  last_elastic and last_wg_elastic, which hold U_coh) stays at KE_0 within
  2e-5 of it at every step (measured 5e-7 .. 2.6e-6: velocity Verlet's
  error). The grains separate, and the kinetic energy after equals the one
  before within 1e-6 (measured 2e-7 .. 8.3e-7, 1e-8 of the well): the energy
  the cohesion took is given back. That residue is the integrator's: at dt/2
  it is at least 1.8 times smaller (measured 2.4 .. 5.3 times).
- damped (e = 0.3): the grains stick (cohesion holds them; the bound state's
  KE + U_el + U_coh < 0), and the energy lost equals the dissipation
  integrated (diss + wg_diss + the sticking springs' work, over the samples):
  KE_0 - (KE + U) = int Gamma within 1e-5 (measured 1.3e-7 .. 3e-7), while
  the dissipated energy exceeds the kinetic energy the grains came with
  (1.2 .. 6 KE_0).
- check_forces: the re-evaluated forces (with the cohesion's, on the pair and
  on the walls) equal LIGGGHTS' (the compute stops with an ERROR otherwise).
Each on 1 and 2 MPI ranks (the pair across the ranks' boundary).
"""
import os
import sys

import harness

MODEL, TARGET = sys.argv[1], sys.argv[2]
R, RHO, K, V0 = 0.0005, 2500.0, 3e5, 0.02
DT = 5e-8
NSTEPS = 12000
checks = harness.Checks(f"test_cohesion {MODEL} {TARGET}")
D = harness.diss
COLS = ["step", "ke", "el", "wg_el", "coh", "wg_coh", "diss", "wg_diss", "stick", "wg_stick", "samples", "nc", "wg_nc"]

LAW = f"model hertz tangential history cohesion {MODEL}"
SETTINGS = "tangential_reduce on"  # a pair style's after its models, a wall's after its geometry
GAP = 1e-6  # the surfaces' gap at the start
if TARGET == "pair":
    ATOMS = (f"create_atoms 1 single {-(R + GAP / 2)!r} 0 0 units box\n"
             f"create_atoms 1 single {R + GAP / 2!r} 0 0 units box\n"
             "set atom 1 vx " + repr(V0 / 2) + "\nset atom 2 vx " + repr(-V0 / 2) + "\n")
    WALL = ""
else:
    ATOMS = f"create_atoms 1 single 0 0 {R + GAP!r} units box\nset atom 1 vz {-V0!r}\n"
    WALL = (f"fix floor all wall/gran {LAW} primitive type 2 zplane 0.0 {SETTINGS}\n" if TARGET == "primitive" else
            f"fix plate all mesh/surface file plate.stl type 2\nfix floor all wall/gran {LAW} mesh n_meshes 1 "
            f"meshes plate {SETTINGS}\n")


def script(e, dt):
    return f"""
units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.004 0.004 -0.002 0.002 -0.001 0.003 units box
create_box 2 box
{ATOMS}set group all diameter {2 * R!r} density {RHO!r}
fix m1 all property/global youngsModulus peratomtype 5e7 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global cohesionEnergyDensity peratomtypepair 2 {K!r} {K!r} {K!r} {K!r}
pair_style gran {LAW} {SETTINGS}
pair_coeff * *
timestep {dt!r}
neighbor 0.0002 bin
neigh_modify delay 0
{WALL}fix integ all nve/sphere
compute d all dissipation every 1 check_forces yes
compute ke all ke
thermo_style custom step c_ke c_d[{D('last_elastic')}] c_d[{D('last_wg_elastic')}] &
  c_d[{D('cohesive_energy')}] c_d[{D('wg_cohesive_energy')}] c_d[{D('diss')}] c_d[{D('wg_diss')}] &
  c_d[{D('stick_power')}] c_d[{D('wg_stick_power')}] c_d[{D('samples')}] c_d[{D('nc')}] c_d[{D('wg_nc')}]
thermo_modify format float %.17g
thermo 1
run {int(round(NSTEPS * DT / dt))}
"""


def current(t, key):
    """The value of a sample-mean column at each step (thermo every step):
    differences of mean x samples."""
    sums = [m * n if n > 0 else 0.0 for m, n in zip(t[key], t["samples"])]
    return [0.0] + [b - a for a, b in zip(sums, sums[1:])]


def collide(e, np, dt=DT):
    workdir = harness.tmpdir()
    harness.plate_stl(os.path.join(workdir, "plate.stl"), 0.004)  # the mesh floor
    return harness.run(script(e, dt), np=np, workdir=workdir, timeout=600)


returned = {}
for np in (1, 2):
    for e in (1.0, 0.3):
        res = collide(e, np)
        name = f"{MODEL} {TARGET}, e = {e}, {np} rank(s)"
        if not checks.check(res.returncode == 0, f"{name}: runs ({res.errors()[:2] or res.output[-400:]})"):
            continue
        checks.check("check_forces at step" in res.output and "are not counted" not in res.output,
                     f"{name}: the contact is counted, its forces checked")
        t = res.runs(COLS)[-1]
        t = {k: [x for x, m in zip(v, t["samples"]) if m > 0] for k, v in t.items()}  # from the first sample on
        n = len(t["step"])
        stored = [t["el"][k] + t["wg_el"][k] for k in range(n)]
        total = [t["ke"][k] + stored[k] for k in range(n)]
        coh = [a + b for a, b in zip(current(t, "coh"), current(t, "wg_coh"))]
        nc = [a + b for a, b in zip(current(t, "nc"), current(t, "wg_nc"))]
        well = max(-c for c in coh)
        touched = sum(1 for c in nc if c > 0.5)
        ke0, end = t["ke"][0], {k: v[-1] for k, v in t.items()}
        checks.check(touched > 1000, f"{name}: in contact over {touched} of {n} steps")
        if e == 1.0:
            excursion = max(abs(x - ke0) for x in total) / ke0
            apart = nc[-1] < 0.5 and stored[-1] == 0
            back = end["ke"] / ke0 - 1
            returned[np] = back
            print(f"{name}: KE {ke0:.6e} J, well depth max|U_coh| {well:.6e} J ({well / ke0:.2f} KE); "
                  f"largest |KE + U_el + U_coh - KE_0| {excursion:.2e} KE_0; apart at the end: {apart}; "
                  f"KE after / before - 1 = {back:+.2e}")
            checks.check(well > ke0, f"{name}: the cohesion's well ({well:.3e} J) is deeper than the kinetic energy")
            checks.check(excursion < 2e-5, f"{name}: KE + U_el + U_coh conserved within 2e-5 of KE_0 "
                                           f"({excursion:.2e}; leaving U_coh out would make it >= 1)")
            checks.check(apart and abs(back) < 1e-6,
                         f"{name}: the grains separate with their kinetic energy back within 1e-6 ({back:+.2e})")
            checks.check(end["diss"] == 0 and end["wg_diss"] == 0, f"{name}: no dissipation without damping")
        else:
            dissipated = (end["diss"] + end["wg_diss"] + end["stick"] + end["wg_stick"]) * end["samples"] * DT
            lost = ke0 - (end["ke"] + stored[-1])
            bal = dissipated / lost - 1
            print(f"{name}: KE {ke0:.6e} J -> {end['ke']:.3e} J, stored {stored[-1]:.6e} J (cohesion "
                  f"{coh[-1]:.6e}); dissipated {dissipated:.6e} J ({dissipated / ke0:.2f} KE_0); balance {bal:+.2e}")
            checks.check(nc[-1] > 0.5 and stored[-1] < 0, f"{name}: the grains stick, bound (stored {stored[-1]:.3e} J)")
            checks.check(dissipated > 1.1 * ke0, f"{name}: more dissipated than the kinetic energy they came with")
            checks.check(abs(bal) < 1e-5, f"{name}: KE_0 - (KE + U) = the dissipation integrated within 1e-5 "
                                          f"({bal:+.2e})")
# the kinetic energy not returned is velocity Verlet's: it halves with dt
res = collide(1.0, 1, DT / 2)
if checks.check(res.returncode == 0 and 1 in returned, f"undamped at dt/2: runs ({res.errors()[:2]})"):
    t = res.runs(COLS)[-1]
    half = t["ke"][-1] / t["ke"][0] - 1
    checks.check(abs(half) < abs(returned[1]) / 1.8,
                 f"{MODEL} {TARGET}: KE after / before - 1 falls with dt ({returned[1]:+.2e} at dt, {half:+.2e} at dt/2): "
                 "the integrator's error, which vanishes as dt -> 0")
checks.done()
