"""The same shear cell on both engines: one packing (inputs/lammps/in.shear's
stages 1-4 with 600 grains, written with write_data, its wall grains by ID) read by LIGGGHTS
(inputs/contact_law.lmp, hertz/stiffness + history) and by LAMMPS
(inputs/lammps/contact_law.lmp, gran/hertz/history), both with gammat = 0,
where the two laws differ only in the spin's lever arm (R against
R - delta/2), the same walls, the same wall speed (I = 0.1): after 3 strain of
shear, mu (Eq. 7, contact stresses of the slab), phi and Z measured by
compute dissipation over 80 strain agree within 2 standard errors (20 blocks),
and that standard error (of the difference) is at most half the tolerance
of "the same" (TOL: 2 % of mu, 1 % of phi, 3 % of Z), so that a noisy
window cannot pass on its error bar.
The contact history starts from zero on both (data files do not hold it).
Skipped (exit 77) without liggghts-friction.

    test_cross_engine.py [granular | material]

granular: LAMMPS runs the same law as `pair_style granular`
(inputs/lammps/contact_law_granular.lmp: hertz with E = kn, damping
viscoelastic with eta_n = gn, tangential mindlin with kt and no damping),
whose torque's lever arm is R - delta/2 as LIGGGHTS', but whose contact-point
velocity takes the full radii: the laws are not the same, so the check is of
equivalence, not identity: the difference with two standard errors on
either side lies within the tolerance of "the same" (|d| + 2 se <= TOL), with
the same bound on se. (Seen 2026-12-22: phi 0.5047 and 0.5056, 2.4 standard
errors apart, 0.18 %; gran/hertz/history's full radius in both gave 0.5044.)

material: both engines run a law from material parameters:
LIGGGHTS `model hertz` with Young's modulus, Poisson's ratio 0.25,
restitution 0.5 and tangential damping (inputs/contact_law_material.lmp),
LAMMPS `hertz/material` with the same E and nu, `damping tsuji` and `mindlin
NULL` (inputs/lammps/contact_law_material.lmp). The normal and tangential
stiffness are the same; the damping is made the same by giving tsuji the
restitution whose polynomial (Tsuji's, as LAMMPS' PairGranular::coeff
converts it) equals sqrt(5) |beta(0.5)| (solved here), and its tangential
ratio sqrt(2 (1 - nu) / (2 - nu)). What remains different: the lever arm
(LAMMPS' tangential velocity takes the full radii), and the sliding rule
(LIGGGHTS drops the tangential damping at the cap, LAMMPS caps the damped
force): an equivalence check as for granular, and the two rates printed.
"""
import math
import os
import re
import sys

import lmp_harness as h

if not os.path.exists(h.LIGGGHTS):
    print(f"test_cross_engine: skipped: no LIGGGHTS build ({h.LIGGGHTS})")
    sys.exit(77)

MODE = sys.argv[1] if len(sys.argv) > 1 else ""
if MODE not in ("", "granular", "material"):
    sys.exit(f"test_cross_engine: unknown argument {MODE} (granular, material or none)")
GRANULAR = MODE != ""  # a law LAMMPS computes otherwise than LIGGGHTS: an equivalence check
CELL = dict(h.CELL)
if MODE == "material":
    NU_MAT, E_MAT = 0.25, 0.5
    beta = math.log(E_MAT) / math.sqrt(math.log(E_MAT) ** 2 + math.pi ** 2)

    def tsuji(c):  # PairGranular::coeff's conversion of a restitution for damping tsuji
        return (1.2728 - 4.2783 * c + 11.087 * c ** 2 - 22.348 * c ** 3 + 27.467 * c ** 4 - 18.022 * c ** 5
                + 4.8218 * c ** 6)
    lo, hi = 0.0, 1.0  # tsuji falls from 1.27 at 0 to 0 at 1
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if tsuji(mid) > math.sqrt(5) * abs(beta) else (lo, mid)
    CELL.update(nu_mat=NU_MAT, e_mat=E_MAT, tsuji_cor=repr(0.5 * (lo + hi)))
BLOCKS, WINDOW, SETTLE = 20, 80.0, 3.0  # 10 blocks of 0.8 strain: standard error 1.5 x TOL/2 in mu (2.4: 1.15 x)
KEYS = ["mu7", "phi", "Z", "gn_norm", "gs_norm", "I", "samples"]
# relative: the engines agree within this; the rates <Gamma_n>/Gamma~ and
# <Gamma_s>/Gamma~ are printed, not checked (seen 2026-12-22: gs_norm 0.0351,
# 0.0356 classic, 0.0354 granular, standard errors 0.5 %: the laws' lever arms
# and LAMMPS' full-radius slip velocity move it by 1-1.5 %)
TOL = {"mu7": 0.02, "phi": 0.01, "Z": 0.03}
PACK = """
include ${inputs}/shear_params.lmp
include ${inputs}/lammps/shear_pack.lmp
include ${inputs}/shear_start.lmp
print "packed Vw ${Vw} dt ${dt}"
write_dump bot custom bot.ids id modify sort id
write_dump top custom top.ids id modify sort id
write_data cross.data nocoeff
"""
HEAD = {  # what differs between the engines' scripts
    "LIGGGHTS": "communicate single vel yes\nread_data {data}\ninclude ${{inputs}}/contact_law" +
                ("_material" if MODE == "material" else "") + ".lmp\n",
    "LAMMPS": "comm_modify vel yes\nread_data {data}\ninclude ${{inputs}}/lammps/contact_law" +
              (f"_{MODE}" if MODE else "") + ".lmp\n",
}
BODY = """
include ${{inputs}}/shear_params.lmp
units si
atom_style sphere
atom_modify map array
boundary p f p
processors * 1 *
newton off
{head}neighbor $(0.2*v_d) bin
neigh_modify delay 0
timestep {dt}
group bot id {bot}
group top id {top}
group flow subtract all bot top
fix integ flow nve/sphere
fix walls all pressure/wall bottom bot top top pressure ${{P}} vx {vw}
thermo_modify lost error norm no
thermo 10000
run 1
variable nstrain equal ceil({gap}/(2*{vw}*{dt})/10)*10
variable nblk equal ceil({window}/{blocks}*v_nstrain/10)*10
variable nblk equal ${{nblk}}
run $(ceil({settle}*v_nstrain/v_nblk)*v_nblk-step)  # settle; thermo writes at multiples of nblk
compute diss flow dissipation wall walls every 10 start $(step+10)
thermo_style custom step {cols}
thermo_modify format float %.15g
thermo ${{nblk}}
run $({blocks}*v_nblk)
"""


def blocks(res):
    """Per-block means of each key from the compute's running means at block ends."""
    t = res.runs(["step"] + KEYS)[-1]
    out = {k: [] for k in KEYS[:-1]}
    n_prev, prev = 0.0, {k: 0.0 for k in KEYS[:-1]}
    for row in range(len(t["step"])):
        n = t["samples"][row]
        if n <= n_prev:
            continue
        for k in KEYS[:-1]:
            out[k].append((t[k][row] * n - prev[k] * n_prev) / (n - n_prev))
            prev[k] = t[k][row]
        n_prev = n
    return out


def one_type(src, dst):
    """The LAMMPS packing has two atom types (small, large); LIGGGHTS' contact
    law is set for one: write the data file with every atom of type 1."""
    lines = open(src).read().splitlines()
    out, section = [], None
    for line in lines:
        if re.match(r"^\s*\d+\s+atom types", line):
            line = "1 atom types"
        elif line.strip() and line.strip()[0].isalpha():
            section = line.split()[0]
        elif section == "Atoms" and line.strip():
            f = line.split()
            f[1] = "1"
            line = " ".join(f)
        out.append(line)
    open(dst, "w").write("\n".join(out) + "\n")


checks = h.Checks("test_cross_engine" + (f" {MODE}" if MODE else ""))
pack = h.run(PACK, np=2, variables=dict(CELL, strain=SETTLE), timeout=900)
if not checks.check(pack.returncode == 0, f"packing on LAMMPS ({pack.errors()[:1]})"):
    checks.done()
p = pack.printed("packed")
data = os.path.join(pack.workdir, "cross1.data")
ids = {}  # the wall grains of the packing, by ID (data files do not hold groups)
for wall in ("bot", "top"):
    lines = open(os.path.join(pack.workdir, f"{wall}.ids")).read().splitlines()
    ids[wall] = " ".join(lines[lines.index("ITEM: ATOMS id") + 1:])
one_type(os.path.join(pack.workdir, "cross.data"), data)
stats = {}
for engine, exe in (("LIGGGHTS", h.LIGGGHTS), ("LAMMPS", h.LAMMPS)):
    script = BODY.format(head=HEAD[engine].format(data=data), dt=repr(p["dt"]), vw=repr(p["Vw"]), gap=h.wall("gap"), bot=ids["bot"],
                         top=ids["top"], window=WINDOW, blocks=BLOCKS, settle=SETTLE,
                         cols=" ".join(f"c_diss[{h.diss(k)}]" for k in KEYS))
    r = h.run(script, np=2, variables=CELL, exe=exe, timeout=1500)
    if not checks.check(r.returncode == 0, f"{engine}: run ({r.errors()[:1]})"):
        continue
    b = blocks(r)
    if not checks.check(len(b["mu7"]) == BLOCKS, f"{engine}: {len(b['mu7'])} blocks of {BLOCKS}"):
        continue
    stats[engine] = {k: h.block_mean_error(v, nblocks=BLOCKS) for k, v in b.items()}
    print(engine + ": " + ", ".join(f"{k} {m:.5g} +- {e:.2g}" for k, (m, e) in stats[engine].items()))
if len(stats) == 2:
    for k in ("mu7", "phi", "Z"):
        (ma, ea), (mb, eb) = stats["LIGGGHTS"][k], stats["LAMMPS"][k]
        se = (ea ** 2 + eb ** 2) ** 0.5
        tol = TOL[k] * 0.5 * (ma + mb)
        checks.check(se <= tol / 2, f"{k}: standard error of the difference {se:.4f} <= half the tolerance "
                                    f"{TOL[k]:.0%} ({tol / 2:.4f})")
        if GRANULAR:  # different laws: equivalence within the tolerance
            checks.check(abs(ma - mb) + 2 * se <= tol,
                         f"{k}: LIGGGHTS {ma:.4f} and LAMMPS {MODE} {mb:.4f} differ by {abs(ma - mb):.4f} "
                         f"({abs(ma - mb) / se:.1f} standard errors); with 2 standard errors {abs(ma - mb) + 2 * se:.4f} "
                         f"<= the tolerance {TOL[k]:.0%} ({tol:.4f})")
        else:
            checks.check(abs(ma - mb) <= 2 * se,
                         f"{k}: LIGGGHTS {ma:.4f} and LAMMPS {mb:.4f} differ by {abs(ma - mb):.4f} <= 2 standard "
                         f"errors ({2 * se:.4f})")
checks.done()
