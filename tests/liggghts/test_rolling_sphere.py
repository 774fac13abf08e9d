"""A sphere rolling on a plane against rolling resistance, against the closed
form, with compute dissipation counting the wall contact.

    test_rolling_sphere.py MODEL WALL

MODEL: cdt, epsd, epsd2 or epsd3 (`rolling_friction MODEL` of a `fix wall/gran model hertz
tangential history` floor, coefficientRollingFriction MU_R); WALL: primitive
(a zplane) or mesh (a plate of two triangles).

A 1 mm grain settles on the floor under gravity, is set sliding (v_x = V0,
no spin: LIGGGHTS 3.8's `set` has no omega), and friction spins it up until it
rolls without slip (v_x = w_y c); the window starts after that. The floor's rolling torque is a constant M = mu_r F_el R
against the spin (cdt; epsd2's spring reaches that cap within a few steps and
stays there while the grain rolls one way), F_el = m g at rest, and the
friction force keeps the contact point still. With the contact radius
c = R - overlap/2 (LIGGGHTS' lever for the friction force):

    m a = F_t,   I dw/dt = -F_t c - M,   a = c dw/dt
    =>  a = -M c / (I + m c^2),   I = 2/5 m R^2     (= -mu_r g / 1.4 for c = R)

Checks, on 1 and 2 MPI ranks:
- the deceleration, a least-squares slope of v_x(t) over the window, equals
  the closed form within 1e-5 (measured: 2e-10; the grain's vertical and the
  tangential spring's oscillations are damped before the window);
- the kinetic energy lost (LIGGGHTS' compute ke + erotate/sphere) equals the
  integral of the wall contact's work, all channels (wg_diss +
  wg_stick_power + wg_roll_spring_power), within 2e-4 (measured: 3e-5, the
  size of the normal spring's and gravity's energy changes, left out), and the rolling
  dissipation wg_gr_sum carries at least 95 % of it (the grain does not slide:
  wg_sliding_fraction 0);
- check_forces: the re-evaluated force and torque equal LIGGGHTS' (the
  compute stops with an ERROR otherwise).
"""
import math
import os
import sys

import harness

MODEL, WALL = sys.argv[1], sys.argv[2]
# epsd, epsd3: a rolling dashpot below the cap (rolling one way, the spring sits at the cap: no dashpot then)
DASHPOT = ("fix m6 all property/global coefficientRollingViscousDamping peratomtypepair 2 0.3 0.3 0.3 0.3\n"
           if MODEL in ("epsd", "epsd3") else "") + \
    ("fix m7 all property/global rollingStiffness scalar 1.5\n" if MODEL == "epsd3" else "")
R, RHO, G, MU_R, V0, DT = 0.0005, 2500.0, 9.81, 0.3, 0.03, 2e-7
MASS = RHO * 4.0 / 3.0 * math.pi * R ** 3
# 4 ms to settle (the normal contact's period is ~0.1 ms); 5 ms to roll (the slip V0 falls at (2 mu - mu_r / 0.4) g,
# 9.8 m/s^2 here: 3.1 ms); a 3 ms window
NSETTLE, NSLIDE, NWIN = 20000, 25000, 15000
checks = harness.Checks(f"test_rolling_sphere {MODEL} {WALL}")
D = harness.diss
COLS = ["step", "vx", "wy", "z", "ekin", "wg_diss", "wg_stick_power", "wg_roll_spring_power", "wg_gr_sum", "samples",
        "wg_sliding_fraction", "wg_nc"]

LAW = f"model hertz tangential history rolling_friction {MODEL}"
FLOOR = (f"fix floor all wall/gran {LAW} primitive type 2 zplane 0.0\n" if WALL == "primitive" else
         f"fix plate all mesh/surface file plate.stl type 2\nfix floor all wall/gran {LAW} mesh n_meshes 1 meshes plate\n")
SCRIPT = f"""
units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.012 0.012 -0.004 0.004 -0.002 0.004 units box
create_box 2 box
create_atoms 1 single -0.008 0 {R * 0.999!r} units box
set atom 1 diameter {2 * R!r} density {RHO!r}
fix m1 all property/global youngsModulus peratomtype 5e7 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.3 0.3 0.3 0.3
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 {MU_R!r} {MU_R!r} {MU_R!r} {MU_R!r}
{DASHPOT}pair_style gran model hertz tangential history rolling_friction {MODEL}
pair_coeff * *
timestep {DT!r}
neighbor 0.0002 bin
neigh_modify delay 0
{FLOOR}fix grav all gravity {G!r} vector 0 0 -1
fix integ all nve/sphere
run {NSETTLE}
velocity all set {V0!r} 0 0 units box
run {NSLIDE}
compute d all dissipation every 1 start $(step+1) check_forces yes
compute ke all ke
compute rke all erotate/sphere
variable ekin equal c_ke+c_rke
variable vx equal vx[1]
variable wy equal omegay[1]
variable z equal z[1]
thermo_style custom step v_vx v_wy v_z v_ekin c_d[{D('wg_diss')}] c_d[{D('wg_stick_power')}] &
  c_d[{D('wg_roll_spring_power')}] c_d[{D('wg_gr_sum')}] c_d[{D('samples')}] c_d[{D('wg_sliding_fraction')}] &
  c_d[{D('wg_nc')}]
thermo_modify format float %.17g
thermo {NWIN // 200}
run {NWIN}
"""

for np in (1, 2):
    workdir = harness.tmpdir()
    harness.plate_stl(os.path.join(workdir, "plate.stl"), 0.01)  # the mesh floor
    res = harness.run(SCRIPT, np=np, workdir=workdir, timeout=600)
    name = f"{MODEL}, {WALL} floor, {np} rank(s)"
    if not checks.check(res.returncode == 0, f"{name}: runs ({res.errors()[:2] or res.output[-400:]})"):
        continue
    checks.check("check_forces at step" in res.output and "are not counted" not in res.output,
                 f"{name}: the floor's contacts are counted, forces and torques checked")
    t = res.runs(COLS)[-1]
    steps = [s - t["step"][0] for s in t["step"]]
    times = [s * DT for s in steps]
    # the deceleration: least-squares slope of v_x(t)
    n = len(times)
    tm, vm = sum(times) / n, sum(t["vx"]) / n
    slope = sum((a - tm) * (b - vm) for a, b in zip(times, t["vx"])) / sum((a - tm) ** 2 for a in times)
    overlap = R - sum(t["z"]) / n
    c = R - overlap / 2
    inertia = 0.4 * MASS * R * R
    torque = MU_R * MASS * G * R
    expected = -torque * c / (inertia + MASS * c * c)
    err = slope / expected - 1
    print(f"{name}: v_x {t['vx'][0]:.6f} -> {t['vx'][-1]:.6f} m/s over {NWIN} steps; overlap {overlap:.3e} m; "
          f"deceleration {slope:.6f} m/s^2, closed form {expected:.6f} (-mu_r g / 1.4 = {-MU_R * G / 1.4:.6f}); "
          f"error {err:+.2e}")
    checks.check(t["vx"][-1] > 0.2 * t["vx"][0], f"{name}: the grain still rolls at the end ({t['vx'][-1]:.4f} m/s)")
    checks.check(abs(err) < 1e-5, f"{name}: deceleration = closed form within 1e-5 ({err:+.2e})")
    end = {k: v[-1] for k, v in t.items()}
    samples = end["samples"]
    work = (end["wg_diss"] + end["wg_stick_power"] + end["wg_roll_spring_power"]) * samples * DT
    rolling = end["wg_gr_sum"] * samples * DT
    lost = t["ekin"][0] - end["ekin"]
    # the kinetic energy at the first thermo line is that of step 0 of the run, before the first sample
    bal = work / lost - 1
    print(f"{name}: kinetic energy lost {lost:.6e} J, the wall contact's work {work:.6e} J (rolling dissipation "
          f"{rolling:.6e} J, {rolling / lost:.1%}); balance {bal:+.2e}; sliding fraction {end['wg_sliding_fraction']}")
    checks.check(samples == NWIN, f"{name}: {samples:.0f} samples")
    checks.check(abs(bal) < 2e-4, f"{name}: energy lost = the contact's work within 2e-4 ({bal:+.2e})")
    checks.check(rolling > 0.95 * lost and end["wg_sliding_fraction"] == 0.0,
                 f"{name}: the rolling resistance dissipates it ({rolling / lost:.1%}), no sliding")
checks.done()
