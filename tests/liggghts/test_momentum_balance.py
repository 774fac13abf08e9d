"""Momentum balance at high I (issue 12): in steady simple shear without
gravity the total stress (contact + kinetic) is uniform across the gap, so
the walls' shear and normal stresses (fix pressure/wall, every step) equal
the bulk's total shear and normal stresses (compute dissipation, the inner
slab), and the energy balance closes.

A 600-grain cell at I = 0.5 is sheared 60 t_P to steady state (t_P =
d sqrt(rho/P)), then measured over 16 blocks of 10 t_P. Values are ratios of
window means; errors are jackknife standard errors over the blocks (10 t_P
is longer than the walls' correlation time at this I: the walls' normal
stress of a sloshing layer stays correlated over several t_P, and blocks of
2 t_P understate the error by 2-3x, docs/friction-measures.md).

Tolerance (statistical): |r| <= max(3 standard errors, 2 %) for the shear
and the normal stress, with the standard error itself <= 1 % (half the 2 %:
a noisy window cannot pass on its error bar); the energy balance, an
identity of the dynamics up to the integrator's error, within 1 %.

    test_momentum_balance.py
"""
import math

import numpy as np

import harness

I = 0.5
CELL = dict(N=600, hd=8, nthermo=100000, np_pack=20000, tcomp=20, stiff=1e3, I=I, strain=2.0)
D = harness.diss
checks = harness.Checks("test_momentum_balance")
prep, pv, base = harness.prepare(CELL, np=2, timeout=900)
if not checks.check(prep.returncode == 0, f"prepare: exit {prep.returncode} {prep.errors()[:1]}"):
    checks.done()

NB = 16
KEYS = ["samples", "sigma_yx_total", "sigma_yy_total", "diss", "stick_power", "last_kinetic", "last_elastic",
        "sigma_yx", "mu_total_of_means", "mu6_total_of_means"]
body = f"""
include ${{inputs}}/columns.lmp
variable tP equal ${{tP}}
variable nb equal ceil(10*v_tP/${{dt}})
run $(ceil(60*v_tP/v_dt))
compute d flow dissipation wall walls every 5 start $(step+1)
fix blk all ave/time 1 ${{nb}} ${{nb}} f_walls[${{col_wall_shear}}] f_walls[${{col_wall_sigma_top}}] &
    f_walls[${{col_wall_sigma_bottom}}] f_walls[${{col_wall_power}}] ave one
thermo_style custom step {" ".join(f"c_d[{D(k)}]" for k in KEYS)} f_blk[1] f_blk[2] f_blk[3] f_blk[4]
thermo_modify format float %.15g
thermo ${{nb}}
run $({NB}*v_nb)
"""
r = harness.run(harness.CONTINUE_HEAD.format(restart=base, vw=repr(pv["Vw"])) + body, np=2, variables=CELL,
                timeout=1800)
if checks.check(r.returncode == 0, f"measured run ({r.errors()[:1]})"):
    t = r.runs(["step"] + KEYS + ["shear", "sig_top", "sig_bot", "power"])[-1]
    rows = list(zip(*[t[k] for k in ["step"] + KEYS + ["shear", "sig_top", "sig_bot", "power"]]))
    rows = [dict(zip(["step"] + KEYS + ["shear", "sig_top", "sig_bot", "power"], row)) for row in rows]
    rows = [row for row in rows if row["samples"] > 0]
    blocks = []
    for a, b in zip(rows, rows[1:]):  # the compute's running means -> each block's own means
        na, nb_ = a["samples"], b["samples"]
        blk = {k: (nb_ * b[k] - na * a[k]) / (nb_ - na) for k in ("sigma_yx_total", "sigma_yy_total", "diss",
                                                                  "stick_power", "sigma_yx")}
        blk.update(shear=b["shear"], sigma=0.5 * (b["sig_top"] + b["sig_bot"]), power=b["power"],
                   d_e=(b["last_kinetic"] - a["last_kinetic"]) + (b["last_elastic"] - a["last_elastic"]),
                   steps=b["step"] - a["step"])
        blocks.append(blk)
    n = len(blocks)
    checks.check(n >= NB - 1, f"{n} blocks of 10 t_P")
    arr = {k: np.array([b[k] for b in blocks]) for k in blocks[0]}
    dt = pv["dt"]

    def values(m):
        return dict(r_shear=m["shear"] / m["sigma_yx_total"] - 1, r_normal=m["sigma"] / m["sigma_yy_total"] - 1,
                    r_energy=(m["power"] * m["steps"] * dt - (m["diss"] + m["stick_power"]) * m["steps"] * dt
                              - m["d_e"]) / (m["power"] * m["steps"] * dt))

    full = values({k: v.mean() for k, v in arr.items()})
    loo = [values({k: (v.sum() - v[i]) / (n - 1) for k, v in arr.items()}) for i in range(n)]
    err = {k: math.sqrt((n - 1) / n * sum((x[k] - np.mean([y[k] for y in loo])) ** 2 for x in loo)) for k in full}
    kin = 1 - arr["sigma_yx"].mean() / arr["sigma_yx_total"].mean()
    print(f"I = {I}: kinetic part of the bulk shear stress {kin:.3%}; "
          + ", ".join(f"{k} {full[k]:+.4f} +- {err[k]:.4f}" for k in full))
    for k in ("r_shear", "r_normal"):
        checks.check(err[k] <= 0.01, f"{k}: standard error {err[k]:.2%} <= 1 % (half the 2 % tolerance)")
        tol = max(3 * err[k], 0.02)
        checks.check(abs(full[k]) <= tol, f"{k}: walls against the bulk's total stress {full[k]:+.2%} "
                                          f"(|r| <= max(3 x {err[k]:.2%}, 2 %))")
    checks.check(abs(full["r_energy"]) < 0.01, f"energy balance closes: {full['r_energy']:+.2e} (< 1 %)")
    r_contact = arr["shear"].mean() / arr["sigma_yx"].mean() - 1
    checks.check(r_contact > max(3 * err["r_shear"], 0.02),
                 f"the contact stress alone (Eq. 7) misses the balance: walls {r_contact:+.2%} above it, beyond the "
                 f"tolerance: the kinetic stress ({kin:.2%} of the total) is what closes it")
checks.done()
