"""A grain that enters a `fix wall/gran/region` region through its surface
from the outside. LAMMPS 20210929's region walls act on the grains inside the
region only (FixWallGranRegion::post_force skips a grain the region does not
match): a grain whose centre crosses the surface meets a wall force at once,
at an overlap of almost a radius, and the elastic energy of that overlap is
work of no force (granular/in.pour.drum leaves 960 grains above its drum this
way: its dynamic group for delete_atoms is never evaluated). The compute books
it in wg_entry_power, the stored energy of each contact formed with the
grain's centre outside the region a step before, over the step.

The scene: one grain (d 1, density 1) moves at vz = 1 from z = -0.3 through
the plane region z >= 0 of an undamped hooke/history wall (kn 1000), no
gravity; the wall throws it back into the region. Truths not from the compute:
- its centre's first position inside, z1 (LAMMPS' thermo), gives the energy
  the contact starts with, U0 = kn (r - z1)^2 / 2: the channel's integral,
  wg_entry_power x samples x dt, must equal it to 1e-12;
- the kinetic energy LAMMPS' compute ke gains must be U0 within velocity
  Verlet's error on the spring: (omega dt)^2 U0 (its energy error) plus one
  step's spring work at the exit, kn (v_out dt)^2 (the contact ends inside a
  step);
- the grains' energy balance, Delta KE + W_contacts - the walls' input
  (wg_power_in + wg_entry_power), closes within that bound; without the
  channel it would miss by U0 (~480 times the initial kinetic energy);
- the compute's WARNING names the one entry.
The same entry sampled every 10 steps (start 5): found all the same (the
entries are tracked every step, like jkr's breaks), its integral = U0 and
the WARNING. The same grain approaching the wall from inside (z = 0.7, vz = -1) bounces:
no entry (the channel 0, no WARNING), and the kinetic energy is kept within
the same bound. 1 and 2 ranks.
"""
import math

import lmp_harness as h

KN, R, DT = 1000.0, 0.5, 0.001
MASS = math.pi / 6  # d 1, density 1
SCRIPT = """
units lj
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -2 2 -2 2 -2 2 units box
create_box 1 box
create_atoms 1 single 0 0 {z0} units box
set group all diameter 1.0
set group all density 1.0
pair_style gran/hooke/history 1000 NULL 0 NULL 0.5 0
pair_coeff * *
region floor plane 0 0 0 0 0 1 side in units box
neighbor 0.2 bin
timestep {dt}
velocity all set 0 0 {vz}
fix 1 all nve/sphere
fix w all wall/gran/region hooke/history {kn} NULL 0 NULL 0.5 0 region floor
compute diss all dissipation every {every} start {start}
compute ke all ke
variable pz equal z[1]
variable ekin equal c_ke
thermo_style custom step v_pz v_ekin c_diss[{entry}] c_diss[{power_in}] c_diss[{work}] c_diss[{samples}] c_diss[{wg_nc}]
thermo_modify format float %.17g norm no
thermo 1
run {steps}
"""
KEYS = ["step", "z", "ke", "entry", "power_in", "work", "samples", "wg_nc"]
checks = h.Checks("test_lammps_region_entry")
for np in (1, 2):
    for case, z0, vz, steps, every in (("from outside", -0.3, 1.0, 380, 1), ("from inside", 0.7, -1.0, 480, 1),
                                       ("from outside, every 10", -0.3, 1.0, 385, 10)):
        script = SCRIPT.format(z0=z0, vz=vz, dt=DT, kn=KN, steps=steps, every=every, start=every // 2 or 1,
                               entry=h.diss("wg_entry_power"),
                               power_in=h.diss("wg_power_in"), work=h.diss("wg_diss"), samples=h.diss("samples"),
                               wg_nc=h.diss("wg_nc"))
        r = h.run(script, np=np, timeout=120)
        name = f"{case}, {np} rank(s)"
        if not checks.check(r.returncode == 0, f"{name}: runs ({r.errors()[:1]})"):
            continue
        t = r.runs(KEYS)[-1]
        n = t["samples"][-1]
        ke0, ke1 = t["ke"][0], t["ke"][-1]
        # the running means times the samples times the time each covers
        entry = t["entry"][-1] * n * every * DT
        walls_in = (t["power_in"][-1] + t["entry"][-1]) * n * every * DT
        work = t["work"][-1] * n * every * DT
        touched = [z for z in t["z"] if 0.0 <= z < R]  # steps with a wall contact
        entries = [e for e in t["entry"] if not math.isnan(e)]  # NaN before the first sample
        warned = [line for line in r.output.splitlines() if "formed with the grain's centre outside" in line]
        v_out = math.sqrt(2 * ke1 / MASS)
        omega = math.sqrt(KN / MASS)
        if case.startswith("from outside"):
            z1 = next(z for z in t["z"] if z > 0.0)
            u0 = 0.5 * KN * (R - z1) ** 2
            bound = (omega * DT) ** 2 * u0 + KN * (v_out * DT) ** 2
            print(f"{name}: z1 {z1:.6g}, U0 {u0:.9g}, channel {entry:.9g}, KE {ke0:.6g} -> {ke1:.6g}, "
                  f"gained - U0 {ke1 - ke0 - u0:+.3e} (bound {bound:.2e})")
            checks.check(len(touched) > 0 and abs(entry / u0 - 1) <= 1e-12,
                         f"{name}: the channel's integral {entry:.12g} = kn (r - z1)^2 / 2 {u0:.12g} "
                         f"({entry / u0 - 1:+.1e})")
            checks.check(abs(ke1 - ke0 - u0) <= bound,
                         f"{name}: the kinetic energy gained {ke1 - ke0:.6g} = U0 {u0:.6g} within {bound:.2g}")
            bal = (ke1 - ke0) + work - walls_in
            if every == 1:  # (sampled every 10 steps, the contact work is a sample of it)
                checks.check(abs(bal) <= bound and u0 > 100 * ke0,
                             f"{name}: the energy balance closes ({bal:+.2e}, bound {bound:.2g}; without the channel "
                             f"{bal + entry:+.3g})")
            checks.check(len(warned) == 1 and " 1 grain-wall contacts" in warned[0],
                         f"{name}: the WARNING names the one entry ({warned[:1]})")
        else:
            bound = KN * (v_out * DT) ** 2 + (omega * DT) ** 2 * ke0
            checks.check(len(touched) > 10 and len(entries) == len(t["entry"]) - 1 and max(entries) == 0.0 and not warned,
                         f"{name}: the grain bounced ({len(touched)} steps in contact), no entry "
                         f"(channel {max(entries):.3g}, {len(warned)} WARNINGs)")
            checks.check(abs(ke1 - ke0) <= bound and abs((ke1 - ke0) + work - walls_in) <= bound,
                         f"{name}: kinetic energy kept ({ke1 - ke0:+.2e}, bound {bound:.2g})")
checks.done()
