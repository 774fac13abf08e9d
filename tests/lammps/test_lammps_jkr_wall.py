"""A jkr wall on LAMMPS (`fix wall/gran granular jkr`, zplane): one grain
thrown at it without damping, no gravity (and at a zcylinder from outside,
and with linear_nohistory, whose history is the touch flag alone). LAMMPS 20210929's wall rule
(FixWallGran::post_force), written here from its source, not from the
compute: with the grain's radius R, E* = 3/4 of the wall's normal_coeffs[0]
(= 4/3 E / (2 (1 - nu)): the wall's own mixing), a_w^3 = 9 pi w R / (4 E*)
and d = a_w^2/R - 2 sqrt(pi w a_w / E*), the grain touches from overlap 0
(its touch flag, history slot 0, then set) while r <= R + d. The JKR
loading curve delta(a) = a^2/R - 2 sqrt(pi w a / E*) (Reff = R, a flat wall)
and its energy U(a) = int F d(delta), F(a) = 4 E* a^3/(3R) - 4 sqrt(pi w E*)
a^(3/2), from formation (delta = 0).
- R = 0.5 (d > 0: the contact holds to overlap -d, where LAMMPS breaks it):
  the grain comes back with less kinetic energy; what it lost (LAMMPS'
  compute ke) = U(a_b), a_b the larger root of delta(a) = -d, within the work
  of one step at the break, |F(a_b)| v dt; the wall channel wg_gjkr_sum
  integrated = U(a_b) to 1e-9; the grain's balance (Delta KE +
  Delta last_wg_elastic + the walls' work) closes within the same bound;
  check_forces against LAMMPS' in contact (<= 1e-12).
- R = 1 (d < 0: the contact forms and breaks at overlap -d > 0): nothing is
  lost (the channel 0, no break booked), and the balance, with the stored
  energy counted from where the contact formed, closes within one step's
  work at the jump of the force where it forms and breaks, 2 |F(-d)| v dt.
- The zcylinder from outside (LAMMPS: delr < 0, rwall = +2 cylinder radii,
  Reff = R 2c / (R + 2c)) breaks at -d as the plane, with that Reff.
1 and 2 ranks. (Before the review: linear_nohistory crashed, the
zcylinder's loss from outside was not booked.)
"""
import math
import re

import lmp_harness as h

E_MOD, NU, W = 1e4, 0.3, 2.0
ESTAR = (4.0 / 3.0 * E_MOD / (2 * (1 - NU))) * 0.75


def delta_of(a, r):  # r: Reff here and below
    return a * a / r - 2 * math.sqrt(math.pi * W * a / ESTAR)


def force_of(a, r):
    return 4 * ESTAR * a ** 3 / (3 * r) - 4 * math.sqrt(math.pi * W * ESTAR) * a ** 1.5


def u_of(a, r):
    """int F d(delta) along the loading curve, up to a constant."""
    return h.jkr_loading_energy(a, r, ESTAR, W)


def radius_at(delta, r):
    """The larger root of delta(a) = delta (bisection above the curve's minimum)."""
    lo = (math.pi * W * r * r / (4 * ESTAR)) ** (1 / 3)  # d(delta)/da = 0
    hi = 10 * lo + math.sqrt(abs(delta) * r) * 10
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if delta_of(mid, r) < delta else (lo, mid)
    return 0.5 * (lo + hi)


def wall_d(r):  # the grain's radius (LAMMPS' pulloff_distance takes it, not Reff)
    a_w = (9 * math.pi * W * r / (4 * ESTAR)) ** (1 / 3)
    return delta_of(a_w, r)


SCRIPT = """
units lj
atom_style sphere
atom_modify map array
boundary f f f
newton on
comm_modify vel yes
region box block -3 3 -3 3 -1 5 units box
create_box 1 box
create_atoms 1 single {x0} 0 {z0} units box
set group all diameter {diam}
set group all density 1.0
pair_style granular
pair_coeff * * hertz 1e4 0.0 tangential linear_history 0.0 0.0 0.0 damping velocity
neighbor 0.3 bin
timestep {dt}
velocity all set {vx} 0 {vz}
fix 1 all nve/sphere
fix w all wall/gran granular jkr {E} 0.0 {nu} {w} tangential {tangential} damping velocity {wall}
compute diss all dissipation every 1 start 1 check_forces yes
compute ke all ke
variable ekin equal c_ke
variable pz equal {gap}
thermo_style custom step v_pz v_ekin c_diss[{wg_diss}] c_diss[{gjkr}] c_diss[{elastic}] c_diss[{samples}] c_diss[{wg_nc}]
thermo_modify format float %.17g norm no
thermo 1
run 1
run {n1}
run {n2}
"""
KEYS = ["step", "z", "ke", "wg_diss", "gjkr", "elastic", "samples", "wg_nc"]
DT = 1e-4
checks = h.Checks("test_lammps_jkr_wall")
CYL = 1.0  # the zcylinder's radius
# (name, grain radius, the wall, tangential model): a zplane from above, the zcylinder from outside
CASES = [("zplane", 0.5, "zplane 0.0 NULL", "linear_history 0.0 0.0 0.0"),
         ("zplane", 1.0, "zplane 0.0 NULL", "linear_history 0.0 0.0 0.0"),
         ("zplane, linear_nohistory (touch flag alone in the history)", 0.5, "zplane 0.0 NULL",
          "linear_nohistory 0.0 0.0"),
         ("zcylinder from outside", 0.5, f"zcylinder {CYL}", "linear_history 0.0 0.0 0.0")]
for np in (1, 2):
    for label, r, wall, tangential in CASES:
        cyl = wall.startswith("zcylinder")
        reff = r * (2 * CYL) / (r + 2 * CYL) if cyl else r  # LAMMPS' rwall = +2 cylinder radii outside
        d = wall_d(r)
        m = math.pi / 6 * (2 * r) ** 3
        if d > 0:
            a_b = radius_at(-d, reff)
            u_b = u_of(a_b, reff) - u_of(radius_at(0.0, reff), reff)
            ke0 = 3 * u_b
        else:
            a_b, u_b = radius_at(-d, reff), 0.0
            ke0 = 3 * abs(u_of(a_b, reff) - u_of(radius_at(0.0, reff), reff)) + 1e-3
        v = math.sqrt(2 * ke0 / m)
        n1 = int(0.02 / v / DT) + 5  # the second run starts in contact: check_forces there
        n2 = int(2 * (r + 0.02) / v / DT) + 400
        # the gap between the grain's surface and the wall, from its centre
        gap = f"sqrt(x[1]^2+y[1]^2)-{CYL}" if cyl else "z[1]"
        start = dict(x0=CYL + r + 0.02, z0=0.0, vx=-v, vz=0.0) if cyl else dict(x0=0.0, z0=r + 0.02, vx=0.0, vz=-v)
        script = SCRIPT.format(diam=2 * r, dt=DT, E=E_MOD, nu=NU, w=W, n1=n1, n2=n2, wall=wall, tangential=tangential,
                               gap=gap, **start,
                               wg_diss=h.diss("wg_diss"), gjkr=h.diss("wg_gjkr_sum"),
                               elastic=h.diss("last_wg_elastic"), samples=h.diss("samples"), wg_nc=h.diss("wg_nc"))
        res = h.run(script, np=np, timeout=300)
        name = f"{label}, R {r} (d {d:+.3g}), {np} rank(s)"
        if not checks.check(res.returncode == 0, f"{name}: runs ({res.errors()[:1]})"):
            continue
        tables = res.runs(KEYS)
        t = {k: [x for tab in tables for x in tab[k]] for k in KEYS}
        n = t["samples"][-1]
        k0, k1 = t["ke"][0], t["ke"][-1]
        lost = t["gjkr"][-1] * n * DT
        work = t["wg_diss"][-1] * n * DT
        bal = (k1 - k0) + t["elastic"][-1] + work
        touched = sum(1 for z in t["z"] if z < r)
        left = t["z"][-1] > r - min(d, 0.0) + 1e-3
        bound = abs(force_of(a_b, reff)) * math.sqrt(2 * max(k1, ke0) / m) * DT * (1 if d > 0 else 2)
        cfs = re.findall(r"check_forces at step (\d+): \d+ grains, the largest difference from LAMMPS's force (\S+)",
                         res.output)
        print(f"{name}: KE {k0:.9g} -> {k1:.9g}, lost {k0 - k1:.6g}; U(a_b) {u_b:.6g}; channel {lost:.9g}; "
              f"balance {bal:+.3e} (bound {bound:.2g}); {touched} steps touching; checks {cfs[:2]}")
        checks.check(touched > 20 and left, f"{name}: the grain touched ({touched} steps) and left")
        if d > 0:
            checks.check(abs((k0 - k1) - u_b) <= bound,
                         f"{name}: the kinetic energy lost {k0 - k1:.6g} = U(a_b) {u_b:.6g} within {bound:.2g}")
            checks.check(abs(lost / u_b - 1) < 1e-9, f"{name}: the break channel's integral {lost:.9g} = U(a_b) "
                                                      f"({lost / u_b - 1:+.1e})")
        else:
            checks.check(lost == 0.0 and abs(k1 - k0) <= bound,
                         f"{name}: nothing lost (channel {lost:.3g}, KE change {k1 - k0:+.2e}, bound {bound:.2g})")
        checks.check(abs(bal) <= bound, f"{name}: energy balance closes ({bal:+.2e}, bound {bound:.2g})")
        checks.check(len(cfs) == 3 and all(float(f) <= 1e-12 for _, f in cfs),
                     f"{name}: forces as LAMMPS' at each run's first sample, the third's in contact ({cfs[:3]})")
checks.done()
