"""dt-convergence of the energy closure of compute dissipation sampled every
step: the residual R = (kinetic + elastic energy the grains lose over the
window) - (time integral of the dissipation `diss` + the sticking-spring
work `stick_power`), at dt, dt/2 and dt/4.

The scene: K = 8 two-grain collisions far apart in one box (grains of 1 and
1.2 mm, hertz/stiffness, k_n 1e9, gamma_n 3e8, friction 0.3, no tangential
damping), each pair's initial gap longer by k/K of the distance the grains
close in one step, so that the contacts begin at K phases of the step: a
single collision's residual depends on where in a step its contact begins
(its ratio at successive halvings of dt jumps between 0.2 and 30), the sum
over the phases does not.

Measured on this machine (2026-12-22), R / lost at dt = t_c/44, t_c/89, t_c/178:
  head-on (vn 0.5 m/s)       9.5e-4, 2.4e-4, 6.0e-5  (ratios 4.00, 3.99)
  stick-slip (vt 0.3 m/s)    9.4e-4, 2.4e-4, 5.9e-5  (3.99, 3.99)
  sliding (vt 1.0 m/s)       5.3e-5, 1.4e-5, 3.5e-6  (3.91, 3.87)
so the closure is second order, as velocity Verlet with the rates of the
full-step velocities should be. Asserted: each ratio R(dt)/R(dt/2) within
[3, 5] (order 1.6 .. 2.3: a first-order closure, ratio 2, fails), and
|R| / lost < 1e-3 at t_c/178.

A window that begins during the contacts (head-on, from t = 50 us, mid-way
through them) is first order: the rate sum over the window's steps misses
half a sample at its start, (dt/2) P0 with P0 the dissipation rate of the
window's first step (dt/2 P_N at its end, here 0): measured R/lost 4.3e-3,
1.6e-3, 6.5e-4 at t_c/39, /78, /156 (ratios 2.73, 2.43, falling towards 2),
and R - (dt/2) P0 2.7e-3, 6.6e-4, 1.6e-4 (ratios 4.05, 4.02). Asserted: the raw
ratio at the finest pair < 3, the corrected ratios within [3, 5]. This is
why a landing pile measured over a window cut through its contacts (or with
gravity's work summed as m g.v(t+dt) dt, the same rectangle rule: a grain
in free fall for a time T gets m g^2 T dt/2 too much) closes at first order,
unless the rates at the window's two ends are equal.

    test_dissipation_dt.py
"""
import math

import harness

D = harness.diss
K = 8                      # onset phases
GAP = 2e-5                 # [m] initial gap of the first pair
T_END = 6e-4               # [s] long after the contacts (t_c ~ 1.8e-5 s)
T_CUT = 5e-5               # [s] start of the cut window (the contacts run from ~4e-5 s)
DTS = (4e-7, 2e-7, 1e-7)   # t_c/44, t_c/89, t_c/178
DTS_CUT = (2e-7, 1e-7, 5e-8)
KEYS = ["diss", "stick_power", "nc", "samples", "last_elastic"]
# lattice_script's law (hertz/stiffness, k_n 1e9, k_t 5e8, friction 0.3, no
# tangential damping) with gamma_n 3e8, as test_dissipation_collision's
LAW = harness.LATTICE_CONTACT_LAW.replace("gamman peratomtypepair 1 1e8", "gamman peratomtypepair 1 3e8").replace(
    "timestep 2e-7\n", "")
assert "3e8" in LAW and "timestep" not in LAW
SCENES = [("head-on", 0.5, 0.0), ("stick-slip", 0.5, 0.3), ("sliding", 0.5, 1.0)]


def script(vn, vt, dt, cut=False):
    """K pairs 3 mm apart in z, approaching along x at vn with relative
    tangential velocity vt along y; the window of every step sampled runs to
    T_END, from the start or (cut) from T_CUT, where a second compute gives
    the elastic energy and a third the rates of that step."""
    lines = ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton off",
             "communicate single vel yes",
             f"region box block -0.01 0.01 -0.01 0.01 -0.002 {0.003 * K + 0.002} units box", "create_box 1 box"]
    for k in range(K):
        x = (0.0011 + GAP + k / K * vn * dt) / 2
        lines += [f"create_atoms 1 single {-x!r} 0 {0.003 * k} units box", f"create_atoms 1 single {x!r} 0 {0.003 * k} units box"]
    lines += ["set group all density 2500", "set group all diameter 0.001", f"group b id 2:{2 * K}:2",
              "set group b diameter 0.0012", "group a subtract all b",
              f"velocity a set {vn / 2} {vt / 2} 0 units box", f"velocity b set {-vn / 2} {-vt / 2} 0 units box"]
    s = "\n" + "\n".join(lines) + "\n" + LAW + f"timestep {dt!r}\nneighbor 0.0002 bin\nfix integ all nve/sphere\n"
    window = harness.energy_window(KEYS, "tangential_damping off")
    if cut:
        n0 = int(round(T_CUT / dt))
        s += (f"compute el all dissipation every 1 tangential_damping off\n"
              f"compute p0 all dissipation every 1 tangential_damping off start {n0}\nrun {n0}\n")
        window = window.replace("thermo_style custom step v_etot", "thermo_style custom step v_etot "
                                f"c_el[{D('last_elastic')}] c_p0[{D('diss')}] c_p0[{D('stick_power')}]")
    return s + window


def residual(res, dt, cut=False):
    """(R, lost, P0, contact steps per pair) of a run of script()."""
    names = ["step", "etot"] + (["el0", "p0", "s0"] if cut else []) + KEYS
    t = res.runs(names)[-1]
    n = t["samples"][-1]
    el0 = t["el0"][0] if cut else 0.0
    lost = t["etot"][0] + el0 - t["etot"][-1] - t["last_elastic"][-1]
    work = (t["diss"][-1] + t["stick_power"][-1]) * n * dt
    p0 = t["p0"][0] + t["s0"][0] if cut else 0.0
    return lost - work, lost, p0, t["nc"][-1] * n / K


def ratios(values):
    return [a / b if b else math.inf for a, b in zip(values, values[1:])]


checks = harness.Checks("test_dissipation_dt")
jobs = [dict(script=script(vn, vt, dt), variables=dict(nsteps=int(round(T_END / dt))), timeout=300)
        for _, vn, vt in SCENES for dt in DTS]
jobs += [dict(script=script(0.5, 0.0, dt, cut=True), variables=dict(nsteps=int(round((T_END - T_CUT) / dt))),
              timeout=300) for dt in DTS_CUT]
results = iter(harness.run_many(jobs))
for name, vn, vt in SCENES:
    rows = []
    for dt in DTS:
        res = next(results)
        if checks.check(res.returncode == 0, f"{name} dt={dt}: run ({res.errors()[:1]})"):
            rows.append(residual(res, dt))
    if len(rows) != len(DTS):
        continue
    rel = [r / lost for r, lost, _, _ in rows]
    q = ratios([r for r, _, _, _ in rows])
    print(f"{name}: R/lost " + ", ".join(f"{x:.3e} at t_c/{c:.0f}" for x, (_, _, _, c) in zip(rel, rows)) +
          f"; ratios {', '.join(f'{x:.3f}' for x in q)}")
    checks.check(all(3.0 <= x <= 5.0 for x in q),
                 f"{name}: second order, R(dt)/R(dt/2) = {', '.join(f'{x:.3f}' for x in q)} within [3, 5]")
    checks.check(abs(rel[-1]) < 1e-3, f"{name}: |R|/lost = {abs(rel[-1]):.2e} < 1e-3 at dt = {DTS[-1]}")

rows = []
for dt in DTS_CUT:
    res = next(results)
    if checks.check(res.returncode == 0, f"cut window dt={dt}: run ({res.errors()[:1]})"):
        rows.append(residual(res, dt, cut=True))
if len(rows) == len(DTS_CUT):
    raw = ratios([r for r, _, _, _ in rows])
    corrected = [r - dt / 2 * p0 for (r, _, p0, _), dt in zip(rows, DTS_CUT)]
    fixed = ratios(corrected)
    print("window begun mid-contact (head-on): R/lost " +
          ", ".join(f"{r / lost:.3e}" for r, lost, _, _ in rows) + f" (ratios {', '.join(f'{x:.3f}' for x in raw)}); "
          f"R - dt/2 P0: " + ", ".join(f"{c / lost:.3e}" for c, (_, lost, _, _) in zip(corrected, rows)) +
          f" (ratios {', '.join(f'{x:.3f}' for x in fixed)})")
    checks.check(all(p0 > 0 for _, _, p0, _ in rows), "cut window: the contacts dissipate at its start (P0 > 0)")
    checks.check(raw[-1] < 3.0, f"cut window: the raw residual is not second order (last ratio {raw[-1]:.3f} < 3)")
    checks.check(all(3.0 <= x <= 5.0 for x in fixed),
                 f"cut window: R - (dt/2) P0 is second order (ratios {', '.join(f'{x:.3f}' for x in fixed)} within [3, 5])")
checks.done()
