"""fix pressure/wall state: walls move rigidly (translation only, zero spin),
1 and 2 MPI ranks give the same wall trajectory, and a restart in the middle
continues the run as if uninterrupted.

One packing is made and sheared briefly on 1 rank, then written to a restart
file; every comparison starts from that file."""
import os

import cells
import harness

CELL = dict(cells.SHEAR, I=0.1, strain=0.3)
NSTEP = 2000  # steps compared after the restart point (~4 t_P, ~0.4 strain)


# Re-creates the styles after read_restart (LIGGGHTS restores atoms, groups,
# the box, contact history and fix pressure/wall's state, but not pair/fix
# settings), then runs with thermo every 100 steps.
CONTINUE = harness.CONTINUE_HEAD + """group walls union bot top
thermo_style custom step f_walls[${{col_wall_sigma_top}}] f_walls[${{col_wall_gap}}] f_walls[${{col_wall_vy}}] &
             f_walls[${{col_wall_power}}] f_walls[${{col_wall_work}}]
thermo_modify lost error norm no format float %.15g
thermo 100
{body}
"""
COLS = "step sigma_top gap vy power work".split()  # the columns above, by key

checks = harness.Checks("test_wall_state")
prep, pv, base = harness.prepare(CELL, np=1, timeout=900)
if not checks.check(prep.returncode == 0, f"prepare packing: exit {prep.returncode} {prep.errors()[:1]}"):
    checks.done()
vw = pv["Vw"]


def cont(np, restart, body):
    script = CONTINUE.format(restart=restart, vw=repr(vw), body=body)
    return harness.run(script, np=np, variables=dict(CELL), timeout=900)


# (a) Continuous run on 1 rank, dumping wall grains at start and end, with a
# restart file written half-way.
DUMP = ('dump {name} walls custom 1 {name}.dump id x y z vx vy vz omegax omegay omegaz\n'
        'dump_modify {name} sort id format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"\n'
        'run 0\nundump {name}\n')
dump = (DUMP.format(name="start") + f"run {NSTEP // 2}\nwrite_restart mid.restart\nrun {NSTEP // 2}\n" +
        DUMP.format(name="end"))
one = cont(1, base, dump)
checks.check(one.returncode == 0, f"1-rank run: exit {one.returncode} {one.errors()[:1]}")


def read_dump(path):
    frames, lines = [], open(path).read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            n = int(lines[i + 3])
            box_x = [float(v) for v in lines[i + 5].split()]
            rows = [[float(v) for v in l.split()] for l in lines[i + 9:i + 9 + n]]
            frames.append((int(lines[i + 1]), box_x[1] - box_x[0], {int(r[0]): r[1:] for r in rows}))
            i += 9 + n
        else:
            i += 1
    return frames


(s_a, _, a), (s_b, _, b) = (read_dump(os.path.join(one.workdir, f))[0] for f in ("start.dump", "end.dump"))
lx = pv["lx"]  # exact; the dump header has 6 digits
dt = pv["dt"]
checks.check(s_b - s_a == NSTEP, f"wall dump frames {NSTEP} steps apart (steps {s_a}, {s_b})")
top_y = max(r[1] for r in a.values())
bot_y = min(r[1] for r in a.values())
spreads = []
for name, sel in (("top", lambda r: r[1] > 0.5 * (top_y + bot_y)), ("bottom", lambda r: r[1] <= 0.5 * (top_y + bot_y))):
    ids = [i for i, r in a.items() if sel(r)]
    expect_dx = (1 if name == "top" else -1) * vw * NSTEP * dt
    # undo periodic wrapping in x: the image nearest the expected displacement
    dx = [(b[i][0] - a[i][0]) - lx * round((b[i][0] - a[i][0] - expect_dx) / lx) for i in ids]
    dy = [b[i][1] - a[i][1] for i in ids]
    dz = [b[i][2] - a[i][2] for i in ids]
    spread = max(max(v) - min(v) for v in (dx, dy))
    spreads.append(spread)
    print(f"{name} wall: {len(ids)} grains, displacement x {dx[0]:.6e} y {dy[0]:.6e}; spread {spread:.2e} m; "
          f"max |dz| {max(abs(v) for v in dz):.1e}")
    checks.check(abs(dx[0] - expect_dx) < 1e-9 * abs(expect_dx),
                 f"{name} wall: x displacement {dx[0]:.9e} = V t = {expect_dx:.9e}")
    checks.check(spread < 1e-12 and max(abs(v) for v in dz) == 0.0,
                 f"{name} wall moves rigidly: displacement spread {spread:.2e} m < 1e-12 m (1e-9 d), no z motion")
    spin = max(abs(v) for i in ids for v in b[i][6:9])
    vz = max(abs(b[i][5]) for i in ids)
    checks.check(spin == 0.0 and vz == 0.0, f"{name} wall: zero spin and zero z velocity (max {spin}, {vz})")
    vxs = {b[i][3] for i in ids}
    checks.check(len(vxs) == 1 and abs(abs(vxs.pop()) - vw) < 1e-12 * vw, f"{name} wall: every grain at vx = +-{vw:.6g}")

# (b) Same run on 2 ranks.
# The same commands (a `run 0` re-evaluates forces in its set-up and so is part
# of the trajectory).
two = cont(2, base, dump)
checks.check(two.returncode == 0, f"2-rank run: exit {two.returncode} {two.errors()[:1]}")
t1 = [t for t in one.runs(COLS) if len(t["step"]) > 2]  # drop the run 0 of the dumps
t2 = [t for t in two.runs(COLS) if len(t["step"]) > 2]


def rel_diff(ta, tb, col, scale):
    return max(abs(x - y) / scale for x, y in zip(ta[col], tb[col]))


gap_scale = t1[0]["gap"][0]
P = float(CELL.get("P", 1000))
for k in range(2):
    dgap = rel_diff(t1[k], t2[k], "gap", gap_scale)
    dsig = rel_diff(t1[k], t2[k], "sigma_top", P)
    print(f"1 vs 2 ranks, part {k + 1}: max |gap1-gap2|/gap {dgap:.2e}, max |sig1-sig2|/P {dsig:.2e}")
# The force sums differ in the order of additions between rank counts; the
# granular dynamics amplifies that round-off (~1e-16) chaotically, so over
# 2000 steps we allow 1e-9 of the gap and 1e-6 of P.
checks.check(max(rel_diff(t1[k], t2[k], "gap", gap_scale) for k in range(2)) < 1e-9,
             "1 and 2 ranks: same gap trajectory within 1e-9 relative")
checks.check(max(rel_diff(t1[k], t2[k], "sigma_top", P) for k in range(2)) < 1e-6,
             "1 and 2 ranks: same wall stress trajectory within 1e-6 P")

# (c) Restart in the middle, continued on 1 rank.
mid = cont(1, os.path.join(one.workdir, "mid.restart"), f"run {NSTEP // 2}")
checks.check(mid.returncode == 0, f"restarted run: exit {mid.returncode} {mid.errors()[:1]}")
tm = mid.runs(COLS)[0]
ref = t1[1]
for col, scale, tol in (("gap", gap_scale, 1e-12), ("vy", vw, 1e-9), ("sigma_top", P, 1e-9),
                        ("work", max(abs(v) for v in ref["work"]), 1e-9)):
    d = rel_diff(ref, tm, col, scale)
    checks.check(tm["step"] == ref["step"] and d < tol,
                 f"restart continues as uninterrupted: {col} max diff {d:.2e} (relative) < {tol}")
checks.done()
