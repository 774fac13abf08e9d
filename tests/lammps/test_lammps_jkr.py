"""pair_style granular's jkr on LAMMPS: two grains collide head-on without
damping and separate; the only loss is the stored energy a JKR contact
carries when it breaks at LAMMPS' pull-off point, U(a_p), a closed form of
the JKR loading curve (written here: delta(a) = a^2/R - 2 sqrt(pi w a/E*),
F(a) = 4 E* a^3/(3R) - 4 sqrt(pi w E*) a^3/2, a_p^3 = 9 pi w R^2/(4 E*), U = 0 at
formation, delta = 0). Checked on 1 and 2 ranks (the grains on two ranks):
- the kinetic energy LAMMPS' own compute ke loses = U(a_p) within the work of
  one step at pull-off, |F(a_p)| v_rel dt (the contact breaks somewhere in
  a step: first order in dt, its sign and size set by where; seen at dt 2e-4,
  1e-4, 5e-5, 2.5e-5: -2.2e-2, +1.1e-4, -2.5e-3, -3.2e-4 of U(a_p));
- the compute's pull-off channel integrated, gjkr_sum x samples x dt, = U(a_p)
  to 1e-9 (one break, booked at it);
- the grains' energy balance, Delta KE + Delta last_elastic + integral of
  diss dt = 0 within the same bound;
- check_forces against LAMMPS' forces at the first sample (<= 1e-12).
Also a slower collision in which the grains stick: no pull-off, gjkr_sum 0.
"""
import math
import re

import lmp_harness as h

E_MOD, NU, W, R = 1e4, 0.3, 2.0, 0.5  # Young's modulus, Poisson's ratio, work of adhesion, radius
ESTAR = E_MOD / (2 * (1 - NU * NU))   # LAMMPS: 4/3 E* stored, 3/4 of it used
REFF = R * R / (2 * R)


def u_jkr(a):
    return h.jkr_loading_energy(a, REFF, ESTAR, W)


A0 = (2 * math.sqrt(math.pi * W / ESTAR) * REFF) ** (2 / 3)
AP = (9 * math.pi * W * REFF ** 2 / (4 * ESTAR)) ** (1 / 3)
U_P = u_jkr(AP) - u_jkr(A0)

SCRIPT = """
units lj
atom_style sphere
atom_modify map array
boundary f f f
newton on
comm_modify vel yes
region box block -3 3 -2 2 -2 2 units box
create_box 1 box
create_atoms 1 single -0.56 0 0 units box
create_atoms 1 single 0.56 0 0 units box
set group all diameter 1.0
set group all density 1.0
pair_style granular
pair_coeff * * jkr {E} 0.0 {nu} {w} tangential linear_history 0.0 0.0 0.0 damping velocity
neighbor 0.3 bin
timestep {dt}
variable vx atom (x<0)*{v}-(x>0)*{v}
velocity all set v_vx 0 0
fix 1 all nve/sphere
compute diss all dissipation every 1 start 1 check_forces yes
compute ke all ke
variable ekin equal c_ke
thermo_style custom step v_ekin c_diss[{diss}] c_diss[{gjkr}] c_diss[{last_elastic}] c_diss[{samples}] c_diss[{nc}]
thermo_modify format float %.17g norm no
thermo {steps}
run 3000
run $({steps}-3000)
"""
checks = h.Checks("test_lammps_jkr")
m = math.pi / 6  # grain mass (density 1, d 1)
ke_fast = 3.0 * U_P  # the pair's relative kinetic energy: 3 pull-off energies, it separates
v_fast = math.sqrt(ke_fast / (2 * 0.5 * m))  # each grain at v towards the other: KE = 2 (m v^2 / 2)
DT, STEPS = 1e-4, 12000
for np in (1, 2):
    r = h.run(SCRIPT.format(E=E_MOD, nu=NU, w=W, dt=DT, v=v_fast, steps=STEPS, diss=h.diss("diss"),
                            gjkr=h.diss("gjkr_sum"), last_elastic=h.diss("last_elastic"), samples=h.diss("samples"),
                            nc=h.diss("nc")), np=np, timeout=300)
    if not checks.check(r.returncode == 0, f"{np} rank(s): runs ({r.errors()[:1]})"):
        continue
    t0, t = r.runs(["step", "ke", "diss", "gjkr", "elastic", "samples", "nc"])[-2:]
    ke0, ke1 = t0["ke"][0], t["ke"][-1]
    n = t["samples"][-1]
    lost_ke = ke0 - ke1
    pulloff = t["gjkr"][-1] * n * DT
    work = t["diss"][-1] * n * DT
    bal = (ke1 - ke0) + t["elastic"][-1] + work
    # one step's work at pull-off: |F(a_p)| times the grains' relative speed after it, times dt
    f_p = abs(4 * ESTAR * AP ** 3 / (3 * REFF) - 4 * math.sqrt(math.pi * W * ESTAR) * AP ** 1.5)
    bound = f_p * 2 * math.sqrt(ke1 / m) * DT
    # the second run's first sample (step 3001): the grains in contact, stretched towards pull-off
    cfs = re.findall(r"check_forces at step (\d+): \d+ grains, the largest difference from LAMMPS's force (\S+)", r.output)
    cf = [c for c in cfs if c[0] == "3001"]
    print(f"{np} rank(s): KE {ke0:.6g} -> {ke1:.6g}, lost {lost_ke:.6g}; U(a_p) {U_P:.6g}; pull-off channel "
          f"{pulloff:.9g}; diss integral {work:.6g}; balance {bal:+.3e}; contacts at the end {t['nc'][-1]:.3g}")
    checks.check(abs(lost_ke - U_P) <= bound, f"{np} rank(s): the kinetic energy lost {lost_ke:.6g} = U(a_p) "
                                              f"{U_P:.6g} within one step's work at pull-off {bound:.2g} "
                                              f"({lost_ke / U_P - 1:+.2e} of it)")
    checks.check(abs(pulloff / U_P - 1) < 1e-9, f"{np} rank(s): the pull-off channel's integral {pulloff:.9g} = "
                                                f"U(a_p) ({pulloff / U_P - 1:+.1e})")
    checks.check(abs(bal) <= bound, f"{np} rank(s): energy balance closes ({bal / U_P:+.2e} of U(a_p); bound "
                                    f"{bound / U_P:.1e})")
    checks.check(len(cf) == 1 and float(cf[0][1]) <= 1e-12 and t["nc"][0] > 0,
                 f"{np} rank(s): forces as LAMMPS' in contact, step 3001 ({cf or r.errors()[:1]}; contacts "
                 f"{t['nc'][0]:.3g})")
# a slow collision: the grains stick, nothing is pulled off
r = h.run(SCRIPT.format(E=E_MOD, nu=NU, w=W, dt=DT, v=0.2 * v_fast, steps=STEPS, diss=h.diss("diss"),
                        gjkr=h.diss("gjkr_sum"), last_elastic=h.diss("last_elastic"), samples=h.diss("samples"),
                        nc=h.diss("nc")), timeout=300)
if checks.check(r.returncode == 0, f"sticking: runs ({r.errors()[:1]})"):
    t = r.runs(["step", "ke", "diss", "gjkr", "elastic", "samples", "nc"])[-1]
    checks.check(t["gjkr"][-1] == 0.0 and t["nc"][-1] > 0,
                 f"sticking: no pull-off (gjkr_sum {t['gjkr'][-1]:.3g}), the contact holds (nc {t['nc'][-1]:.3g})")
checks.done()
