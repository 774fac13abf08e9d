"""compute dissipation under each contact law it supports, against LIGGGHTS'
own forces and the energy LIGGGHTS' integration loses.

    test_contact_laws.py MODEL [no_history]

MODEL: hertz, hooke, hooke/stiffness or hertz/stiffness (pair_style gran model
MODEL tangential history, or tangential no_history), tangential damping on
(LIGGGHTS' default).

- Forces: an oblique two-grain collision (in 3D; the grains spin up), sampled at each of its
  contact steps by a compute created for that step alone. The compute's Eq. 7
  sums over its one contact, sigma_yy V = l_y f_y and sigma_yx V = -l_y f_x
  sgn(gammadot) (reported where sigma_yy > 0), give the contact force on grain 1, which must equal
  LIGGGHTS' fx[1], fy[1] of the same step (the grains touch nothing else) to
  1e-12 relative, in sticking steps and in sliding steps (both must occur).
- Energy: two-grain collisions, head-on and oblique (sliding, and sticking
  and sliding), sampled at every step: the integral of the contact work
  (dissipation + sticking-spring work) equals the kinetic energy (translation
  and rotation, LIGGGHTS' compute ke and erotate/sphere) lost, within 0.5 %
  head-on and 0.1 % oblique, as test_dissipation_collision does for the
  paper's law.
"""
import math
import sys

import harness

MODEL = sys.argv[1]
TANGENTIAL = sys.argv[2] if len(sys.argv) > 2 else "history"
D1, D2, RHO = 0.001, 0.0012, 2500.0
NAME = f"model {MODEL} tangential {TANGENTIAL}"

# Material of each law: the fix property/global entries LIGGGHTS reads.
MATERIAL = {
    "hertz": """fix m1 all property/global youngsModulus peratomtype 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
""",
    "hooke": """fix m1 all property/global youngsModulus peratomtype 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix m5 all property/global characteristicVelocity scalar 0.5
""",
    "hooke/stiffness": """fix m1 all property/global kn peratomtypepair 1 2000
fix m2 all property/global kt peratomtypepair 1 600
fix m3 all property/global gamman peratomtypepair 1 3e4
fix m4 all property/global gammat peratomtypepair 1 {gammat}
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
""",
    "hertz/stiffness": """fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 3e8
fix m4 all property/global gammat peratomtypepair 1 {gammat}
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
""",
}[MODEL]
# The viscous no_history force slides only when gammat |v_t| exceeds mu |Fn|:
# a strong tangential damping there, a moderate one with history.
GAMMAT = {"hooke/stiffness": ("1e4", "1e5"), "hertz/stiffness": ("1e8", "2e9")}
if MODEL in GAMMAT:
    MATERIAL = MATERIAL.replace("{gammat}", GAMMAT[MODEL][TANGENTIAL == "no_history"])


def contact_time(v):
    """Elastic collision time of the two grains at impact speed v [s] (closed forms)."""
    m1, m2 = RHO * math.pi / 6 * D1 ** 3, RHO * math.pi / 6 * D2 ** 3
    meff, reff = m1 * m2 / (m1 + m2), (D1 * D2 / 4) / (D1 + D2)
    k_stiff = 2000.0 if MODEL == "hooke/stiffness" else 1e9
    return harness.elastic_contact_time(MODEL, meff, reff, v, 5e7 / (2 * (1 - 0.3 ** 2)), k_stiff, 0.5)


HEAD = """
units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.005 0.005 -0.005 0.005 -0.005 0.005 units box
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single ${x2} ${y2} 0 units box
set atom 1 diameter 0.001 density 2500
set atom 2 diameter 0.0012 density 2500
group a id 1
group b id 2
velocity a set ${v1x} ${v1y} ${v1z} units box
velocity b set ${v2x} ${v2y} ${v2z} units box
{material}pair_style gran model {model} tangential {tangential}
pair_coeff * *
timestep ${dt}
neighbor 0.0005 bin
fix integ all nve/sphere
"""


def setup(vn, vt, vz, gap):
    """Grain 2 at direction (0.28, 0.96) from grain 1 (mostly along y, so that
    sigma_yy > 0 and the compute reports sigma_yx), `gap` apart (surface to
    surface), closing at vn along the line of centres, sliding at vt in the
    plane and vz out of it."""
    n, t = (0.28, 0.96), (-0.96, 0.28)
    dist = (D1 + D2) / 2 + gap
    v = [vn * n[0] + vt * t[0], vn * n[1] + vt * t[1], vz]  # velocity of 1 relative to 2
    return dict(x2=dist * n[0], y2=dist * n[1], v1x=v[0] / 2, v1y=v[1] / 2, v1z=v[2] / 2,
                v2x=-v[0] / 2, v2y=-v[1] / 2, v2z=-v[2] / 2)


def script(body):
    return HEAD.replace("{material}", MATERIAL).replace("{model}", MODEL).replace("{tangential}", TANGENTIAL) + body


checks = harness.Checks(f"test_contact_laws {NAME}")
D = harness.diss

# ---- forces, one compute per step of the collision
T_C = contact_time(0.5)
DT = T_C / 60
NSTEPS = 75
body = ["variable fx1 equal fx[1]", "variable fy1 equal fy[1]", "variable dy equal y[1]-y[2]", "thermo 1"]
for k in range(NSTEPS):
    body += [f"compute d{k} all dissipation every 1 start $(step+1)",
             f"thermo_style custom step vol v_dy v_fx1 v_fy1 c_d{k}[{D('sigma_yy')}] c_d{k}[{D('sigma_yx')}] "
             f"c_d{k}[{D('gammadot')}] c_d{k}[{D('sliding_fraction')}] c_d{k}[{D('nc')}]",
             "thermo_modify format float %.17g", "run 1", f"uncompute d{k}"]
variables = dict(setup(0.5, 0.35, 0.1, 0.0), dt=DT)
res = harness.run(script("\n".join(body) + "\n"), variables=variables, timeout=900)
if not checks.check(res.returncode == 0, f"{NAME}: force runs ({res.errors()[:2] or res.output[-500:]})"):
    checks.done()
COLS = "step vol dy fx fy syy syx gdot slide nc".split()
rows = [{c: t[c][-1] for c in COLS} for t in res.runs(COLS) if len(t.get("step", [])) >= 2]
worst = {"stick": 0.0, "slide": 0.0}
count = {"stick": 0, "slide": 0}
worst_row = {}
for r in rows:
    if r["nc"] != 1:
        continue
    kind = "slide" if r["slide"] == 1 else "stick"
    fy = r["syy"] * r["vol"] / r["dy"]
    err = abs(fy - r["fy"]) / abs(r["fy"])
    fx = None
    if r["gdot"] != 0 and r["syy"] > 0:
        fx = -r["syx"] * r["vol"] * math.copysign(1.0, r["gdot"]) / r["dy"]
        err = max(err, abs(fx - r["fx"]) / abs(r["fx"]))
    if err >= worst[kind]:
        worst[kind], worst_row[kind] = err, dict(r, fx_ours=fx, fy_ours=fy)
    count[kind] += fx is not None
print(f"{NAME}: {len(rows)} sampled steps, {count['stick']} sticking and {count['slide']} sliding in contact "
      f"with both force components compared; "
      f"largest relative force difference against LIGGGHTS: sticking {worst['stick']:.2e}, "
      f"sliding {worst['slide']:.2e}")
for kind, r in worst_row.items():
    print(f"  worst {kind} step:", {k: f"{v:.17g}" if isinstance(v, float) else v for k, v in r.items()})
checks.check(count["stick"] >= 3 and count["slide"] >= 3,
             f"{NAME}: the collision has sticking ({count['stick']}) and sliding ({count['slide']}) steps")
checks.check(max(worst.values()) < 1e-12,
             f"{NAME}: contact force = LIGGGHTS' fx[1], fy[1] to {max(worst.values()):.1e} (< 1e-12)")

# ---- energy closure of whole collisions
ENERGY = harness.energy_window(["diss", "stick_power", "sliding_fraction", "nc", "gs_act_sum", "samples"])
ECOLS = "step etot diss stick slide nc gs samples".split()


def collide(vn, vt, dt_fraction):
    dt = contact_time(vn) / dt_fraction
    n = int(round(3 * contact_time(vn) / dt))  # contact, then free flight
    res = harness.run(script(ENERGY), variables=dict(setup(vn, vt, 0.0, 0.2 * vn * contact_time(vn)),
                                                     dt=dt, nsteps=n), timeout=600)
    if res.returncode != 0:
        return None, res
    t = res.runs(ECOLS)[0]
    samples = t["samples"][-1]
    lost = t["etot"][0] - t["etot"][-1]
    work = (t["diss"][-1] + t["stick"][-1]) * samples * dt
    return dict(lost=lost, work=work, err=work / lost - 1, e0=t["etot"][0], contact=t["nc"][-1] * samples,
                # sliding_fraction is the mean over the samples with a contact (NaN in the others)
                sliding=t["slide"][-1] * t["nc"][-1] * samples, gs=t["gs"][-1] * samples * dt), res


for label, vn, vt, frac, tol in (("head-on", 0.5, 0.0, 100, 5e-3),
                                 ("oblique sliding", 0.5, 1.0, 100, 1e-3),
                                 ("oblique sticking and sliding", 0.5, 0.3, 100, 1e-3)):
    r, res = collide(vn, vt, frac)
    if not checks.check(r is not None, f"{NAME} {label}: run ({res.errors()[:2]})"):
        continue
    print(f"{NAME} {label}: KE lost {r['lost']:.6e} J ({r['lost'] / r['e0']:.2%}), integral of the contact work "
          f"{r['work']:.6e} J (sliding {r['gs']:.3e} J), error {r['err']:+.2e}; {r['sliding']:.0f} of "
          f"{r['contact']:.0f} contact steps sliding")
    checks.check(r["contact"] >= 50, f"{NAME} {label}: >= 50 steps in contact ({r['contact']:.0f})")
    checks.check(abs(r["err"]) < tol, f"{NAME} {label}: |integral / KE lost - 1| = {abs(r['err']):.2e} < {tol}")
    if vt >= 1.0:
        checks.check(r["sliding"] > r["contact"] / 2 and r["gs"] > 0, f"{NAME} {label}: the contact slides")
    elif vt > 0:
        checks.check(0 < r["sliding"] < r["contact"] / 2, f"{NAME} {label}: the contact sticks and slides")
checks.done()
