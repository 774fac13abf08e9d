"""friction.fields (tools/friction fields): the reading, binning and
histogram functions on small synthetic dumps whose answers are computed by
hand, the pictures drawn from them, and the misuse messages (one line, no
traceback). No engine run (tests/liggghts/test_fields_shear.py runs one).

Truth:
- profile: two frames of four grains at y = 0, 1, 2, 3 (and 10, 11, 12, 13:
  each frame is centred on its mean) in 2 bins: bin 1 holds the grains
  y - y_mean < 0 of both frames, so its mean of diss is (1 + 2 + 5 + 6) / 4 = 3.5,
  bin 2 (3 + 4 + 7 + 8) / 4 = 5.5; counts 4 and 4; in 3 bins (edges on the
  grains; bins [lo, hi), the last closed) counts 1, 1, 2;
- log_histogram: 10 values, 2 of them 0 and 1 negative, 5 inside the edges
  1e-3 .. 1e1 and 2 outside: counts per decade by hand, fractions = counts / 10,
  and the values times Gamma~ over Gamma~ give the same histogram;
- per_sample_global: running means 2, 3, 4 of samples 1, 2, 3 are the
  samples 2, 4, 6;
- the replot of a synthetic run directory whose dumped diss sums to the
  logged samples draws both PNGs; one whose sum is off by 1e-6 stops with the
  closure message.
"""
import os
import tempfile

import numpy as np

import commands
from checklist import Checklist
from friction import columns, fields
from friction.errors import FrictionError

check = Checklist("test_fields")
NR = len(columns.RATE_KEYS)
DISS = columns.rate_index("diss")


def write_atoms(path, step, y, diss, wall=None, drop=None, box_z=(0.0, 0.006)):
    """An atom dump as fields' run writes it (id type x y z radius v_fld_wall c_fld_a[1..NR]);
    column `drop` (a header name) left out."""
    names = ["id", "type", "x", "y", "z", "radius", "v_fld_wall"] + [f"c_fld_a[{k + 1}]" for k in range(NR)]
    n = len(y)
    rows = []
    for k in range(n):
        rates = [0.0] * NR
        rates[DISS - 1] = diss[k]
        rates[columns.rate_index("gn") - 1] = 0.25 * diss[k]
        rates[columns.rate_index("gs") - 1] = 0.75 * diss[k]
        rows.append([k + 1, 1, 0.001 * (k % 6), y[k], 0.003 + 0.0002 * k, 0.0005,
                     (wall[k] if wall is not None else 0)] + rates)
    keep = [i for i, nm in enumerate(names) if nm != drop]
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS pp ff pp\n0 0.006\n"
                f"{min(y) - 0.001} {max(y) + 0.001}\n{box_z[0]} {box_z[1]}\nITEM: ATOMS "
                + " ".join(names[i] for i in keep) + "\n")
        for r in rows:
            f.write(" ".join(repr(r[i]) for i in keep) + "\n")


def write_local(path, step, rates):
    names = [f"c_fld_l[{k + 1}]" for k in range(NR + 2)]
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{len(rates)}\nITEM: BOX BOUNDS pp ff pp\n"
                "0 1\n0 1\n0 1\nITEM: ENTRIES " + " ".join(names) + "\n")
        for k, v in enumerate(rates):
            row = [k + 1, k + 2] + [0.0] * NR
            row[1 + DISS] = v
            row[1 + columns.rate_index("gn")] = 0.25 * v
            row[1 + columns.rate_index("gs")] = 0.75 * v
            f.write(" ".join(repr(float(x)) for x in row) + "\n")


def write_log(path, samples):
    """Thermo rows of fields.sample_lines' thermo_style: [(step, samples, running mean of diss)]."""
    with open(path, "w") as f:
        f.write("Step Atoms ...\n")
        for step, n, mean in samples:
            vals = dict(samples=n, diss=mean, wg_diss=0.0, gjkr_sum=0.0, wg_gjkr_sum=0.0, gamma_tilde=0.5,
                        sigma_yy=1000.0, I=0.1, nc=10.0, Z=3.0)
            f.write(f"{step} 40 " + " ".join(repr(float(vals[k])) for k in fields.GLOBAL_KEYS) + "\n")


with tempfile.TemporaryDirectory() as tmp:
    # ---- reading and the profile
    a1, a2 = os.path.join(tmp, "a1.dump"), os.path.join(tmp, "a2.dump")
    write_atoms(a1, 100, [0.0, 1.0, 2.0, 3.0], [1.0, 2.0, 3.0, 4.0])
    write_atoms(a2, 200, [10.0, 11.0, 12.0, 13.0], [5.0, 6.0, 7.0, 8.0])
    f1, f2 = fields.read_dump(a1, ["diss", "gn", "y"]), fields.read_dump(a2, ["diss"])
    check(f1["step"] == 100 and list(f1["cols"]["diss"]) == [1, 2, 3, 4] and f1["cols"]["gn"][1] == 0.5,
          "read_dump: the step, c_fld_a[k] named by its key (diss, gn)")
    edges, means, counts = fields.profile([f1, f2], 2, ["diss", "gn"])
    check(np.allclose(edges, [-1.5, 0.0, 1.5]) and list(counts) == [4, 4],
          f"profile: bins centred on each frame's mean, 4 grain-samples each (edges {list(edges)}, counts {list(counts)})")
    check(np.allclose(means["diss"], [3.5, 5.5]) and np.allclose(means["gn"], [0.875, 1.375]),
          f"profile: the bin means (1+2+5+6)/4 = 3.5 and (3+4+7+8)/4 = 5.5 (got {list(means['diss'])})")
    _, means3, counts3 = fields.profile([f1], 3, ["diss"])
    check(list(counts3) == [1, 1, 2] and np.allclose(means3["diss"], [1.0, 2.0, 3.5]),
          "profile: 3 bins [lo, hi), the last closed, of one frame (grains on the edges -1.5, -0.5, 0.5, 1.5): "
          f"counts 1, 1, 2, means 1, 2, 3.5 (got {list(counts3)}, {list(means3['diss'])})")

    # ---- the histogram and its normalisation
    v = np.array([0.0, 0.0, -1.0, 2e-3, 5e-3, 2e-2, 0.5, 3.0, 1e-5, 50.0])
    edges = np.logspace(-3, 1, 5)
    h = fields.log_histogram(v, 1.0, edges)
    check(list(h["counts"]) == [2, 1, 1, 1] and h["n"] == 10 and h["zero"] == 2 and h["negative"] == 1
          and h["below"] == 1 and h["above"] == 1,
          f"log_histogram: counts per decade [2, 1, 1, 1], 2 zero, 1 negative, 1 below, 1 above (got {h['counts']})")
    check(np.allclose(h["fraction"], np.array([2, 1, 1, 1]) / 10) and abs(h["fraction"].sum() - 0.5) < 1e-15,
          f"log_histogram: fractions of all 10 values, summing to the 5 inside ({h['fraction'].sum()})")
    gt = 7.3e-4
    h2 = fields.log_histogram(v * gt, gt, edges)
    check(list(h2["counts"]) == list(h["counts"]) and h2["zero"] == 2,
          "log_histogram: the rates times Gamma~, divided by Gamma~, give the same histogram")
    try:
        fields.log_histogram(v, float("nan"), edges)
        check(False, "log_histogram: a Gamma~ that is not positive is refused")
    except FrictionError as e:
        check("Gamma~" in str(e), f"log_histogram: a Gamma~ that is not positive is refused ({e})")

    # ---- the global column per sample, and the closure
    per = fields.per_sample_global([dict(step=s, samples=n, diss=m, wg_diss=0.0, gjkr_sum=0.0, wg_gjkr_sum=0.0)
                                    for s, n, m in ((0, 0, float("nan")), (100, 1, 2.0), (200, 2, 3.0), (300, 3, 4.0))])
    check(per == {100: 2.0, 200: 4.0, 300: 6.0}, f"per_sample_global: running means 2, 3, 4 are the samples 2, 4, 6 ({per})")
    try:
        fields.check_closure([(100, 1.0, 1.0 + 1e-6)], "x")
        check(False, "check_closure: a 1e-6 difference stops")
    except FrictionError as e:
        check("1.00e-06" in str(e) and "step 100" in str(e), f"check_closure: a 1e-6 difference stops ({e})")
    check(fields.check_closure([(100, 1.0, 1.0 + 1e-13)], "x") < 1e-9, "check_closure: 1e-13 passes")

    # ---- a synthetic run directory: the replot draws both PNGs
    work = os.path.join(tmp, "work")
    run = os.path.join(work, "ds1-fast-p21")
    os.makedirs(run)
    ys = list(np.linspace(0.0, 0.02, 40))
    wall = [1] * 4 + [0] * 32 + [1] * 4
    rng = np.random.default_rng(5)
    d1, d2 = rng.uniform(1e-6, 1e-3, 40), rng.uniform(1e-6, 1e-3, 40)
    d1[5] = 0.0
    write_atoms(os.path.join(run, "atoms.1000.dump"), 1000, ys, d1, wall)
    write_atoms(os.path.join(run, "atoms.2000.dump"), 2000, ys, d2, wall)
    c1, c2 = rng.uniform(1e-7, 1e-3, 60), rng.uniform(1e-7, 1e-3, 50)
    write_local(os.path.join(run, "contacts.1000.dump"), 1000, c1)
    write_local(os.path.join(run, "contacts.2000.dump"), 2000, c2)
    s1, s2 = float(d1.sum()), float(d2.sum())
    write_log(os.path.join(run, "log.fields"), [(900, 0, 0.0), (1000, 1, s1), (2000, 2, (s1 + s2) / 2)])
    with open(os.path.join(run, "point.txt"), "w") as f:
        f.write("point 21 I 0.334 state synthetic\n")
    out = os.path.join(tmp, "png")
    argv = commands.friction("fields", "shear", "--point", "21", "--replot", "--work", work, "--out", out)
    rc, so, se = commands.run(argv)
    pngs = [os.path.join(out, n) for n in ("fields-shear.png", "contacts-shear.png")]
    check(rc == 0 and all(os.path.exists(p) and 0 < os.path.getsize(p) < 300_000 for p in pngs),
          f"replot: both PNGs drawn, each < 300 kB (exit {rc}; {se.strip()[-200:]})")
    check("Gamma~ 0.5 W" in so and "2 samples" in so and "110 rows" in so,
          f"replot: Gamma~ from the log's gamma_tilde, 2 samples, 110 contact rows ({so.strip()[:160]})")

    # ---- misuse: one line each, no traceback
    write_log(os.path.join(run, "log.fields"), [(1000, 1, s1 * (1 + 1e-6)), (2000, 2, (s1 * (1 + 1e-6) + s2) / 2)])
    rc, so, se = commands.run(argv)
    check(commands.one_line_error(rc, so, se, "step 1000", "global diss"), f"a dump that does not close: {se.strip()}")
    write_atoms(os.path.join(run, "atoms.2000.dump"), 2000, ys, d2, wall, drop=f"c_fld_a[{DISS}]")
    rc, so, se = commands.run(argv)
    check(commands.one_line_error(rc, so, se, "atoms.2000.dump", "no column diss"), f"a dump missing a column: {se.strip()}")
    rc, so, se = commands.run(commands.friction("fields", "shear", "--point", "21", "--replot", "--work",
                                                os.path.join(tmp, "none"), "--out", out))
    check(commands.one_line_error(rc, so, se, "no such directory"), f"--replot without a run: {se.strip()}")
    state = os.path.join(commands.ROOT, "results", "sweep-state", "ds1-fast")
    for args, needles, what in (
            (["--point", "7", "--state", state], ["--point 7", "no seg_KK.restart", "21"], "a point without a restart"),
            (["--point", "99", "--state", state], ["--point 99", "no point_99"], "an unknown point"),
            (["--point", "x", "--state", state], ["--point"], "a point that is not a number"),
            (["--point", "21", "--state", os.path.join(tmp, "nostate")], ["--state", "no such directory"],
             "a missing state directory"),
            (["--point", "21", "--state", state, "--every", "1"], ["--every 1"], "--every 1")):
        rc, so, se = commands.run(commands.friction("fields", "shear", *args, "--work", work, "--out", out))
        check(commands.one_line_error(rc, so, se, *needles), f"{what}: {se.strip()}")
    rc, so, se = commands.run(commands.friction("fields", "tutorial", "sph_1", "--out", out, "--work", work))
    check(commands.one_line_error(rc, so, se, "sph_1", "packing"), f"a tutorial the compute does not run: {se.strip()}")
check.finish()
