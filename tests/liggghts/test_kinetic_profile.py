"""compute dissipation's kinetic stress and profile, against numpy on
LIGGGHTS' own per-atom dumps of the same steps (a second, independent
implementation of the definitions of docs/compute-dissipation.md):

1. kinetic stress: from dumps of x, v, m, r of the flowing and wall grains at
   the sampled steps, numpy finds the flow-wall contacts (overlap, minimum
   image in x and z), the layer bounds (mean height of the touching wall
   grains), d, the slab, the bins of about one diameter, and
   sum m v' v' / V_slab with v' relative to each bin's mean velocity. The
   compute's time means of sigma_yy_kin, sigma_yx_kin, temperature and
   layer_h must agree to 1e-9 relative (round-off of two summation orders).
2. the choice of the mean profile: numpy's kinetic stress with bins of 2 d
   and of d/2, with the least-squares linear profile, and with the profile
   averaged over the samples, changes mu_total by less than 1 % of its value
   (stated tolerance; at this I the kinetic shear stress is ~1 % of the total
   and the kinetic sigma_yy ~2 %, so 1 % of mu_total allows the kinetic terms
   to move by half of themselves: the test fails if a definition makes them
   meaningless, e.g. no profile subtracted at all, which it also checks).
3. profile (keyword `profile 8`): in one sample, the bins add up to the
   vector's totals to round-off: grains to N_p, Z_b N_b / 2 to N_c, each
   dissipation density times the bin volume to its sum, the contact stress
   times the bin volume to the whole-layer contact stress times V.
4. rank invariance: one sample on 1, 2 and 4 ranks, every new vector column
   and every profile value agree to 1e-10 relative.

    test_kinetic_profile.py
"""
import glob
import os

import numpy as np

import cells
import harness

CELL = dict(cells.SHEAR, I=0.3, strain=2.0)
D = harness.diss
P = harness.columns.profile_index
NBINS = 8
checks = harness.Checks("test_kinetic_profile")
prep, pv, base = harness.prepare(CELL, np=2, timeout=900)
if not checks.check(prep.returncode == 0, f"prepare: exit {prep.returncode} {prep.errors()[:1]}"):
    checks.done()

HEAD = harness.CONTINUE_HEAD + "include ${{inputs}}/columns.lmp\n"
VEC = ["sigma_yy_kin", "sigma_yx_kin", "temperature", "layer_h", "sigma_yy", "sigma_yx", "sigma_yy_total",
       "sigma_yx_total", "mu_total", "mu6_total", "sigma_yy_layer", "sigma_yx_layer", "mu7_layer", "nc", "gn_sum",
       "gs_act_sum", "gamma_t", "stick_power", "gammadot", "samples"]


def cont(np_, body):
    return harness.run(HEAD.format(restart=base, vw=repr(pv["Vw"])) + body, np=np_, variables=dict(CELL),
                       timeout=1200)


def thermo_vec(extra=""):
    return ("thermo_style custom step " + " ".join(f"c_diss[{D(c)}]" for c in VEC) + extra +
            "\nthermo_modify format float %.17g\n")


# ---- 1, 2: ten samples with dumps of the same steps
EVERY, NSAMP = 20, 10
# dumps are written on multiples of EVERY: sample on the same steps
dumps = f"""compute diss flow dissipation wall walls every {EVERY} start $({EVERY}*ceil((step+1)/{EVERY}))
dump dflow flow custom {EVERY} flow.*.dump id mass radius x y z vx vy vz
dump dtop top custom {EVERY} top.*.dump id mass radius x y z vx vy vz
dump dbot bot custom {EVERY} bot.*.dump id mass radius x y z vx vy vz
dump_modify dflow first no format "%d{' %.17g' * 8}"
dump_modify dtop first no format "%d{' %.17g' * 8}"
dump_modify dbot first no format "%d{' %.17g' * 8}"
variable A equal lx*lz
{thermo_vec(' v_A')}thermo {EVERY * NSAMP}
run $({EVERY}*ceil((step+1)/{EVERY})+{EVERY * (NSAMP - 1)}-step)
"""
r = cont(1, dumps)
ok = checks.check(r.returncode == 0, f"dumped run ({r.errors()[:1]})")


def read_dump(path):
    lines = open(path).read().splitlines()
    i = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS")))
    box = [list(map(float, lines[k].split())) for k in range(5, 8)]
    data = np.array([list(map(float, line.split())) for line in lines[i + 1:]])
    return box, data[np.argsort(data[:, 0])]


def kinetic(flow, top, bot, box, bins="d", profile=None):
    """(sigma_yy_kin, -sigma_xy_kin, temperature, h, mean profile per bin) of one snapshot."""
    lx, lz = box[0][1] - box[0][0], box[2][1] - box[2][0]  # for the minimum image (6 digits suffice)
    m, rad, x, v = flow[:, 1], flow[:, 2], flow[:, 3:6], flow[:, 6:9]
    bounds = []
    for wall in (top, bot):
        d = x[:, None, :] - wall[None, :, 3:6]
        d[..., 0] -= lx * np.round(d[..., 0] / lx)
        d[..., 2] -= lz * np.round(d[..., 2] / lz)
        touch = (d ** 2).sum(-1) < (rad[:, None] + wall[None, :, 2]) ** 2
        bounds.append((touch * wall[None, :, 4]).sum() / touch.sum())
    y_hi, y_lo = bounds
    h = y_hi - y_lo
    dmean = np.cbrt(6 * np.sum(4 / 3 * np.pi * rad ** 3) / (np.pi * len(rad)))
    s_lo, s_hi = (y_lo + dmean, y_hi - dmean) if h > 3 * dmean else (y_lo, y_hi)
    y = x[:, 1]
    if bins == "linear":
        A = np.vstack([np.ones_like(y), y]).T
        u = A @ np.linalg.lstsq(A * m[:, None] ** 0.5, v * m[:, None] ** 0.5, rcond=None)[0]
        prof = None
    else:
        scale = {"d": 1.0, "2d": 2.0, "d/2": 0.5}[bins]
        n = max(1, int(np.floor(h / (scale * dmean) + 0.5)))
        k = np.clip(np.floor((y - y_lo) / (h / n)), 0, n - 1).astype(int)
        mb = np.bincount(k, m, n)
        pb = np.stack([np.bincount(k, m * v[:, a], n) for a in range(3)], 1)
        prof = pb / np.where(mb > 0, mb, 1)[:, None]
        u = (profile if profile is not None else prof)[k]
    vp = v - u
    sl = (y >= s_lo) & (y <= s_hi)
    V = AREA * (s_hi - s_lo)
    syy = np.sum(m[sl] * vp[sl, 1] ** 2) / V
    sxy = -np.sum(m[sl] * vp[sl, 0] * vp[sl, 1]) / V  # flow sense: top moves +x
    temp = np.sum(m[sl] * (vp[sl] ** 2).sum(1)) / (3 * np.sum(m[sl]))
    return syy, sxy, temp, h, prof


if ok:
    t = r.runs()[-1]
    got = dict(zip(VEC + ["area"], [t[c][-1] for c in list(t)[1:]]))
    AREA = got["area"]  # the dump header's box has 6 digits only
    steps = sorted(int(os.path.basename(p).split(".")[1]) for p in glob.glob(os.path.join(r.workdir, "flow.*.dump")))
    snaps = []
    for s in steps:
        box, flow = read_dump(os.path.join(r.workdir, f"flow.{s}.dump"))
        _, top = read_dump(os.path.join(r.workdir, f"top.{s}.dump"))
        _, bot = read_dump(os.path.join(r.workdir, f"bot.{s}.dump"))
        snaps.append((box, flow, top, bot))
    checks.check(len(snaps) == NSAMP and got["samples"] == NSAMP, f"{len(snaps)} dumps, {got['samples']:.0f} samples")
    ref = np.array([kinetic(f, tp, b, box)[:4] for box, f, tp, b in snaps]).mean(0)
    for k, name in enumerate(("sigma_yy_kin", "sigma_yx_kin", "temperature", "layer_h")):
        rel = abs(got[name] - ref[k]) / abs(ref[k])
        checks.check(rel < 1e-9, f"{name}: compute {got[name]:.12g}, numpy {ref[k]:.12g} (rel {rel:.1e} < 1e-9)")
    # total-stress mu from the compute's own contact part and each kinetic variant
    c_yy, c_yx = got["sigma_yy"], got["sigma_yx"]
    mu_ref = (c_yx + ref[1]) / (c_yy + ref[0])
    checks.check(abs(got["mu_total"] / mu_ref - 1) < 0.02,
                 f"mu_total {got['mu_total']:.5f} (mean of ratios) near the ratio of means {mu_ref:.5f}")
    print(f"kinetic/total: sigma_yy {ref[0] / (c_yy + ref[0]):.4f}, shear {ref[1] / (c_yx + ref[1]):.4f}")
    mean_prof = np.mean([kinetic(f, tp, b, box)[4] for box, f, tp, b in snaps], axis=0)
    variants = {"bins 2d": dict(bins="2d"), "bins d/2": dict(bins="d/2"), "linear fit": dict(bins="linear"),
                "time-averaged bins": dict(bins="d", profile=mean_prof)}
    for label, kw in variants.items():
        k = np.array([kinetic(f, tp, b, box, **kw)[:2] for box, f, tp, b in snaps]).mean(0)
        mu = (c_yx + k[1]) / (c_yy + k[0])
        checks.check(abs(mu / mu_ref - 1) < 0.01,
                     f"profile as {label}: mu_total {mu:.5f} against {mu_ref:.5f} ({mu / mu_ref - 1:+.2e}, < 1 %); "
                     f"kinetic sigma_yy {k[0]:.4g} against {ref[0]:.4g}, shear {k[1]:.4g} against {ref[1]:.4g}")
    # the test can fail: no profile subtracted (lab-frame velocities) is far off
    k_lab = []
    for box, f, tp, b in snaps:
        m, v = f[:, 1], f[:, 6:9]
        _, _, _, h, _ = kinetic(f, tp, b, box)
        V = (box[0][1] - box[0][0]) * (box[2][1] - box[2][0]) * h
        k_lab.append(np.sum(m * v[:, 0] ** 2) / V)
    checks.check(np.mean(k_lab) > 10 * ref[0], f"without the profile, sum m v_x^2 / V = {np.mean(k_lab):.3g} "
                                                f"is far from the fluctuation stress {ref[0]:.3g}: the check discriminates")

# ---- 3, 4: one sample with the profile, on 1, 2, 4 ranks
one = f"""compute diss flow dissipation wall walls every 1 start $(step+1) profile {NBINS}
fix prof all ave/time 1 1 1 c_diss[*] mode vector file prof.txt
variable A equal lx*lz
{thermo_vec(' v_A')}thermo 1
run 1
""" + "".join(f'print "profile_row {b + 1} ' + " ".join(f"$(c_diss[{b + 1}][{k + 1}])" for k in range(len(harness.columns.PROFILE_KEYS))) + '"\n' for b in range(NBINS))
# LIGGGHTS 3.8's fix ave/time has no c_ID[*]: list the columns
one = one.replace("c_diss[*]", " ".join(f"c_diss[{k + 1}]" for k in range(len(harness.columns.PROFILE_KEYS))))
res = {}
for np_ in (1, 2, 4):
    rr = cont(np_, one)
    if not checks.check(rr.returncode == 0, f"profile run on {np_} ranks ({rr.errors()[:1]})"):
        continue
    t = rr.runs()[-1]
    vec = dict(zip(VEC + ["area"], [t[c][-1] for c in list(t)[1:]]))
    rows = [list(map(float, line.split())) for line in open(os.path.join(rr.workdir, "prof.txt"))
            if line.strip() and not line.startswith("#")]
    ave = np.array([row[1:] for row in rows if len(row) == len(harness.columns.PROFILE_KEYS) + 1])[-NBINS:]
    prof = np.array([list(map(float, line.split()[2:])) for line in rr.output.splitlines()
                     if line.startswith("profile_row ")])
    ok = prof.shape == (NBINS, len(harness.columns.PROFILE_KEYS)) and ave.shape == prof.shape
    if np_ == 1:
        checks.check(ok and np.allclose(ave, prof, rtol=1e-5, atol=1e-12 * np.abs(prof).max()),
                     f"fix ave/time mode vector reads the profile array ({ave.shape} rows x columns, its %g file "
                     f"matches the array)")
    if ok:
        res[np_] = (vec, prof)
if 1 in res:
    vec, prof = res[1]
    col = {k: prof[:, P(k) - 1] for k in harness.columns.PROFILE_KEYS}
    grains_total = col["grains"].sum()
    A = vec["area"]
    Vb = A * vec["layer_h"] / NBINS  # the bins' volume in this one sample
    sums = {
        "N_c": ((col["Z"] * col["grains"] / 2).sum(), vec["nc"]),
        "Gamma_n": ((col["diss_n"] * Vb).sum(), vec["gn_sum"]),
        "-F_t.v_t": ((col["diss_s"] * Vb).sum(), vec["gs_act_sum"]),
        "sticking": ((col["stick"] * Vb).sum(), vec["stick_power"]),
        "contact sigma_yy V": ((col["sigma_yy_contact"] * Vb).sum(), vec["sigma_yy_layer"] * A * vec["layer_h"]),
        "contact shear V": ((col["sigma_yx_contact"] * Vb).sum(), vec["sigma_yx_layer"] * A * vec["layer_h"]),
    }
    for label, (a, b) in sums.items():
        rel = abs(a - b) / max(abs(b), 1e-300)
        checks.check(rel < 1e-10, f"profile bins add up: {label} {a:.12g} = {b:.12g} (rel {rel:.1e} < 1e-10)")
    checks.check(abs(grains_total - round(grains_total)) < 1e-12 and grains_total > 100,
                 f"profile grains add up to a whole number of grains ({grains_total:.6f})")
    worst = 0.0
    for np_ in (2, 4):
        if np_ not in res:
            continue
        v2, p2 = res[np_]
        for k in VEC:
            worst = max(worst, abs(v2[k] - vec[k]) / max(abs(vec[k]), 1e-300))
        scale = np.maximum(np.abs(prof), 1e-300)
        worst = max(worst, float(np.max(np.where(np.abs(prof) > 1e-12 * np.abs(prof).max(0),
                                                 np.abs(p2 - prof) / scale, 0.0))))
    checks.check(len(res) == 3 and worst < 1e-10, f"1, 2, 4 ranks: vector and profile agree to {worst:.1e} (< 1e-10)")
checks.done()
