"""Misuse that used to give plausible-looking wrong numbers without a message
(issue 13): each case now stops with an ERROR naming the style and cause,
warns, or gives the correct number. Every check here failed on the code
before the fix (noted per case). Tiny lattice cells (harness.lattice_script).

    test_misuse.py
"""
import math
import os
from concurrent.futures import ThreadPoolExecutor

import cells
import harness

WALLS = "fix walls all pressure/wall bottom bot top top pressure 1000 vx 0.01"
D = harness.diss
W = harness.wall
checks = harness.Checks("test_misuse")
# cases 3 and 5 run on a sheared packing: it is made (and its runs are done) in
# the background while the lattice cases run (PROCESSORS 2)
POOL = ThreadPoolExecutor(max_workers=2)
CELL = dict(cells.HARD, I=0.1, strain=0.5)
PREPARED = POOL.submit(harness.prepare, CELL, np=1, timeout=900)


def run(extra="", walls=WALLS, **kw):
    return harness.run(harness.lattice_script(walls_fix=walls, extra=extra, **kw), timeout=300)


def has(res, kind, *parts):
    lines = [l for l in res.output.splitlines() if l.startswith(kind)]
    return any(all(p in l for p in parts) for l in lines), lines[:2]


# 1. the time-step guard does not depend on the order of compute and fix
# (before: the compute defined first read P = 0 and printed nothing)
unstable = "timestep 1.2e-5"  # 0.5 t_c of the lattice cell's grains at sqrt(P/rho)
# (an ERROR with keyword timestep_check error; by default a WARNING that names it)
strict = "compute d flow dissipation wall walls timestep_check error"
for order, walls, extra in (("wall fix first", WALLS, f"{strict}\n{unstable}"),
                            ("compute first", "", f"{strict}\n{WALLS}\n{unstable}")):
    r = run(extra, walls=walls)
    ok, lines = has(r, "ERROR", "compute dissipation", "beyond the stability")
    checks.check(r.returncode != 0 and ok, f"dt = 0.5 t_c, {order}, timestep_check error: stability ERROR ({lines})")
r = run(f"compute d flow dissipation wall walls\n{unstable}\nrun 0", walls=WALLS)
ok, lines = has(r, "WARNING", "compute dissipation", "beyond the stability", "timestep_check error")
checks.check(ok, f"dt = 0.5 t_c, by default: a stability WARNING naming timestep_check ({lines})")
r = run(f"compute d flow dissipation wall walls\n{WALLS}", walls="")
checks.check(r.returncode == 0 and "compute dissipation: dt " in r.output,
             "compute defined before the wall fix: the time-step advice is printed")

# 2. a group with wall grains is refused (before: phi 0.715, Z 1.71 reported)
for grp in ("all", "bot"):
    r = run(f"compute d {grp} dissipation wall walls")
    ok, lines = has(r, "ERROR", "compute dissipation", f"group '{grp}' contains", "grains of the walls, fix walls")
    checks.check(r.returncode != 0 and ok, f"group {grp} with wall grains: ERROR ({lines})")

# 3. a group that never touches one wall: WARNING at the end of the run (before: rc 0, phi 0.22, silent).
# On a sheared packing (the lattice cell has no contacts yet).
prep, pv, base = PREPARED.result()
if checks.check(prep.returncode == 0, f"prepare a sheared packing ({prep.errors()[:1]})"):
    head = harness.CONTINUE_HEAD.format(restart=base, vw=repr(pv["Vw"]))
    low = ("variable ymid equal (bound(flow,ymin)+bound(flow,ymax))/2\n"
           "region lower block INF INF INF ${ymid} INF INF units box\ngroup low region lower\n"
           "group lowflow intersect low flow\n")
    r = harness.run(head + low + "compute d lowflow dissipation wall walls every 10\nrun 100\n", variables=CELL)
    ok, lines = has(r, "WARNING", "compute dissipation", "touched the top wall")
    checks.check(r.returncode == 0 and ok and "touched the bottom wall" not in r.output,
                 f"group touching only the bottom wall: WARNING about the top wall ({lines})")
    r = harness.run(head + "compute d flow dissipation wall walls every 10\nrun 100\n", variables=CELL)
    checks.check(r.returncode == 0 and "touched the" not in r.output and "no sample" not in r.output,
                 f"the whole flowing group: no such warning ({r.errors()[:1]})")

# 4. fix pressure/wall follows its groups by name (before: after `group top delete`,
# a new group took the old bit: one set of grains moved, another counted)
probe = f"thermo_style custom step {W('gap')} {W('sigma_top')}\nthermo_modify format float %.17g\n"
ref = run(probe)
dance = probe + ("run 0\ngroup top delete\nregion far block INF INF 0.004 0.005 INF INF units box\n"
                 "group other region far\ngroup top region rt\n")
r = run(dance)
if checks.check(ref.returncode == 0 and r.returncode == 0, f"group dance runs ({r.errors()[:1]})"):
    a, b = ref.runs()[-1], r.runs()[-1]
    checks.check(a["walls[5]"][-1] == b["walls[5]"][-1] and a["walls[1]"][-1] == b["walls[1]"][-1],
                 f"after group delete/re-create the gap and stress are those of the intact run "
                 f"({b['walls[5]'][-1]!r} vs {a['walls[5]'][-1]!r})")

# 5. the wall area follows the box (before: 751 Pa reported against a true F/A of 626), on the sheared packing
if prep.returncode == 0:
    # fix deform changes the box at the end of a step: the forces of step n act in the box of step n-1
    deform = ("compute fy top reduce sum fy\n"
              "fix def all deform 1 x scale 1.1 remap x\n"
              f"thermo_style custom step {W('sigma_top')} c_fy lx lz\nthermo_modify format float %.17g\nthermo 1\n"
              "run 200\n")
    r = harness.run(head + deform, variables=CELL)
    if checks.check(r.returncode == 0, f"fix deform in x runs ({r.errors()[:1]})"):
        t = t0 = r.runs(["step", "walls1", "fy", "lx", "lz"])[-1]
        got, true = t["walls1"][-1], t["fy"][-1] / (t["lx"][-2] * t["lz"][-2])
        checks.check(abs(got - true) <= 1e-12 * abs(true) and true > 100 and t["lx"][-1] > t0["lx"][0] * 1.05,
                     f"sigma_top {got:.9g} = F_y/(lx lz) {true:.9g} (box of the force pass) while lx grew "
                     f"{t['lx'][-1] / t0['lx'][0]:.3f}x")

# 6. contacts with fix wall/gran walls are counted (before: a WARNING that they
# were not, and 0 contacts, 0 dissipation): the bottom row of the lattice, not
# integrated, rests on a primitive wall; the compute's wall force is LIGGGHTS'
# force on the row. A wall whose law the compute does not support is named in a
# WARNING with that law (its contacts are not counted).
wg = "fix wg all wall/gran model hertz/stiffness tangential history primitive type 1 yplane -0.00049\n"
row = (wg + "region rrow block INF INF INF 0.0001 INF INF units box\ngroup row region rrow\n"
       "compute fyrow row reduce sum fy\nvariable nrow equal count(row)\ncompute d all dissipation every 1\n"
       f"thermo_style custom step v_nrow c_fyrow c_d[{D('wg_nc')}] c_d[{D('wg_fy')}] c_d[{D('nc')}] "
       f"c_d[{D('wg_elastic')}]\nthermo_modify format float %.17g")
r = run(row, walls="")
if checks.check(r.returncode == 0 and "not counted" not in r.output,
                f"fix wall/gran: runs, no WARNING about uncounted contacts ({r.errors()[:1]})"):
    t = r.runs(["step", "nrow", "fyrow", "wg_nc", "wg_fy", "nc", "wg_el"])[-1]
    end = {k: v[-1] for k, v in t.items()}
    checks.check(end["wg_nc"] == end["nrow"] == 36 and end["fyrow"] > 0 and end["wg_el"] > 0 and
                 abs(end["wg_fy"] / end["fyrow"] - 1) < 1e-12,
                 f"fix wall/gran: the {end['nrow']:.0f} grains on the wall counted (wg_nc {end['wg_nc']}), their wall "
                 f"force {end['wg_fy']!r} = LIGGGHTS' {end['fyrow']!r}")
# (cohesion sjkr, counted since issue 26, was the example here; rolling_friction luding is not modelled)
roll = ("fix m6 all property/global coefficientRollingFriction peratomtypepair 1 0.1\n"
        "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.1\n"
        "fix m8 all property/global coeffRollingStiffness peratomtypepair 1 0.5\n"
        "fix wg all wall/gran model hertz/stiffness tangential history rolling_friction luding primitive type 1 "
        "yplane -0.0009\n")
r = run(roll + "compute d flow dissipation wall walls")
ok, lines = has(r, "WARNING", "compute dissipation", "fix wg (wall/gran", "not counted", "rolling_friction luding")
checks.check(r.returncode == 0 and ok, f"fix wall/gran with rolling_friction luding: WARNING naming it and its law ({lines})")

# 7. no sample yet: NaN and a WARNING, not zeros (before: mu, Z, phi read 0 and
# variables built on them died with "Divide by 0")
r = run("compute d flow dissipation wall walls start 100000\n"
        f"variable ratio equal c_d[{D('Z')}]/c_d[{D('phi')}]\n"
        f"thermo_style custom step c_d[{D('mu7')}] c_d[{D('samples')}] v_ratio")
ok, lines = has(r, "WARNING", "compute dissipation", "no sample was taken")
t = r.runs()[-1] if r.returncode == 0 and r.runs() else {}
vals = list(t.values())[1:] if t else []
checks.check(r.returncode == 0 and ok and vals and math.isnan(vals[0][-1]) and vals[1][-1] == 0 and
             math.isnan(vals[2][-1]), f"start beyond the run: NaN columns, samples 0, a WARNING ({lines})")

# 8. the same compute ID on another group after read_restart is refused
# (before: it silently continued the old group's statistics)
first = run("compute d flow dissipation wall walls every 10\nrun 50\nwrite_restart mis.restart")
if checks.check(first.returncode == 0, f"restart written ({first.errors()[:1]})"):
    second = f"""
units si
atom_style sphere
atom_modify map array
newton off
communicate single vel yes
read_restart {os.path.join(first.workdir, 'mis.restart')}
neighbor 0.0002 bin
neigh_modify delay 0
{harness.LATTICE_CONTACT_LAW}fix integ flow nve/sphere
{WALLS}
group sub id <> 1 400
group subflow intersect sub flow
compute d subflow dissipation wall walls every 10
thermo_style custom step c_d[{D('mu7')}]
run 20
"""
    r = harness.run(second, timeout=300)
    ok, lines = has(r, "ERROR", "compute dissipation", "group 'flow'", "group 'subflow'")
    checks.check(r.returncode != 0 and ok, f"same ID, other group after read_restart: ERROR ({lines})")

# 14. triclinic boxes are refused by the compute (LIGGGHTS 3.8 itself loses grains in them)
r = harness.run(harness.lattice_script(walls_fix="", extra="change_box all triclinic\n"
                                       f"compute d flow dissipation\nthermo_style custom step c_d[{D('mu7')}]"),
                timeout=300)
ok, lines = has(r, "ERROR", "compute dissipation", "triclinic")
checks.check(r.returncode != 0 and ok, f"triclinic box: ERROR ({lines})")

# 15. time-step advice from a scene at rest: a velocity scale that does not vanish
nowall = dict(walls="")
r = run("fix grav all gravity 9.81 vector 0 -1 0\ncompute d flow dissipation", **nowall)
adv = [l for l in r.output.splitlines() if l.startswith("compute dissipation: dt ")]
checks.check(r.returncode == 0 and adv and "(sqrt(g d) under gravity)" in adv[0] and
             f"impact {math.sqrt(9.81 * 1e-3):.4g} " in adv[0], f"at rest under gravity: sqrt(g d) ({adv[:1]})")
r = run("compute d flow dissipation", **nowall)
checks.check(r.returncode == 0 and "no time-step advice: the grains are at rest" in r.output,
             "at rest without wall or gravity: says why there is no advice")
r = run("compute d flow dissipation impact_velocity 0.5", **nowall)
adv = [l for l in r.output.splitlines() if l.startswith("compute dissipation: dt ")]
checks.check(r.returncode == 0 and adv and "impact 0.5 (keyword impact_velocity)" in adv[0],
             f"keyword impact_velocity: used and named ({adv[:1]})")

# 16. a layer without fix pressure/wall: fixed bounds, or wall groups moved by other fixes
Y0, Y1 = 0.0012, 0.0072
r = run(f"compute d flow dissipation layer {Y0} {Y1} every 100\nvariable n equal count(flow)\n"
        f"variable A equal lx*lz\nthermo_style custom step c_d[{D('phi')}] c_d[{D('layer_h')}] v_n v_A\n"
        "thermo_modify format float %.17g", **nowall)
if checks.check(r.returncode == 0, f"keyword layer runs ({r.errors()[:1]})"):
    t = r.runs(["step", "phi", "h", "n", "A"])[-1]
    want = t["n"][-1] * math.pi * 1e-9 / 6 / (t["A"][-1] * (Y1 - Y0))
    checks.check(abs(t["phi"][-1] / want - 1) < 1e-12 and abs(t["h"][-1] - (Y1 - Y0)) < 1e-15,
                 f"layer {Y0} {Y1}: phi {t['phi'][-1]:.12g} = N pi d^3 / 6 / (A h) {want:.12g}")
both = (f"compute a flow dissipation wall walls every 10\ncompute b flow dissipation wall_groups bot top every 10\n"
        "thermo_style custom step " + " ".join(f"c_a[{harness.diss(m)}] c_b[{harness.diss(m)}]"
                                               for m in harness.DISS_MEANS)
        + "\nthermo_modify format float %.17g")
r = run(both)
if checks.check(r.returncode == 0, f"wall and wall_groups side by side ({r.errors()[:1]})"):
    t = r.runs()[-1]
    cols = list(t)[1:]
    def same(a, b):  # NaN: undefined in both (wg_sliding_fraction without fix wall/gran walls)
        return a == b or (math.isnan(a) and math.isnan(b))
    diff = [harness.DISS_MEANS[k] for k in range(len(harness.DISS_MEANS))
            if harness.DISS_MEANS[k] != "gammadot_wall" and not same(t[cols[2 * k]][-1], t[cols[2 * k + 1]][-1])]
    checks.check(not diff, f"wall_groups bot top = wall walls in every column but gammadot_wall (differ: {diff})")
r = run("group few id <> 200 215\ngroup fewflow intersect few flow\ncompute d fewflow dissipation every 10", **nowall)
ok, lines = has(r, "WARNING", "compute dissipation", "fills a solid fraction of only")
checks.check(r.returncode == 0 and ok, f"a group filling little of the box, no layer keyword: WARNING ({lines})")
for args, expect in (("layer 0.002 0.001", "keyword 'layer': YHI must be above YLO"),
                     ("layer -1 0.005", "keyword 'layer': the bounds must lie inside the box"),
                     ("wall_groups bot nosuch", "keyword 'wall_groups': group 'nosuch' does not exist"),
                     ("wall_groups bot empty", "keyword 'wall_groups': group 'empty' has no atoms"),
                     ("wall walls layer 0 0.005", "keyword 'layer': cannot be combined with 'wall'"),
                     ("impact_velocity 0", "keyword 'impact_velocity': must be > 0")):
    r = run(f"compute d flow dissipation {args}")
    ok, lines = has(r, "ERROR", "compute dissipation", expect)
    checks.check(r.returncode != 0 and ok, f"{args}: ERROR ({lines})")
checks.done()
