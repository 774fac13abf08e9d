"""compute dissipation on LAMMPS, two-grain collisions sampled every step: the
time integral of the dissipation rate equals the kinetic energy (translation
+ rotation, LAMMPS' compute ke and erotate/sphere) lost.

- head-on, three impact velocities, dt <= t_c/50: within 0.5 %, no sliding;
- oblique with sliding (tangential velocity 2x normal), tangential damping off
  and on (gammat = gamman/2, which on LAMMPS counts towards the Coulomb cap and
  is folded into the history): Gamma_n + (-F_t.v_t) + Gamma_t = energy lost
  within 0.1 %, at two time steps;
- oblique without sliding (tangential velocity 0.05x normal, sticks but for
  the last few steps, when the normal force and with it the cap vanish), damping on: the integral of all contact work (dissipation +
  sticking-spring work, which the spring takes away when the contact ends)
  equals the energy lost within 0.1 %;
- elastic normal law (gamman = 0): the integral of -F_t.v_t alone.
"""
import lmp_harness as h

SCRIPT = """
units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single -0.00056 0 0 units box
create_atoms 1 single 0.00056 0 0 units box
set atom 1 diameter 0.001 density 2500
set atom 2 diameter 0.0012 density 2500
group a id 1
group b id 2
velocity a set $(v_vn/2) $(v_vt/2) 0 units box
velocity b set $(-v_vn/2) $(-v_vt/2) 0 units box
pair_style gran/hertz/history 1e9 5e8 ${gn} NULL 0.3 ${damp}
pair_coeff * *
timestep ${dt}
neighbor 0.0002 bin
fix integ all nve/sphere
compute diss all dissipation every 1
compute ke all ke
compute rke all erotate/sphere
variable etot equal c_ke+c_rke
thermo_style custom step v_etot {cols}
thermo_modify format float %.16g
thermo ${nsteps}
run ${nsteps}
"""
KEYS = ["diss", "diss_paper", "sliding_fraction", "nc", "gn_sum", "gs_act_sum", "gamma_t", "stick_power", "samples"]
SCRIPT = SCRIPT.replace("{cols}", " ".join(f"c_diss[{h.diss(c)}]" for c in KEYS))
COLS = ["step", "etot"] + KEYS
T_END = 6e-4  # [s] long after the contact (t_c ~ 2e-5 s)


def collide(vn, vt, dt, gn=3e8, damp=0):
    n = int(round(T_END / dt))
    r = h.run(SCRIPT, variables=dict(vn=vn, vt=vt, dt=dt, nsteps=n, gn=gn, damp=damp), timeout=300)
    if r.returncode != 0:
        return None, r
    t = {k: v[-1] for k, v in r.runs(COLS)[0].items()}
    e0 = r.runs(COLS)[0]["etot"][0]
    s = t["samples"]
    out = {k: t[k] * s * dt for k in ("diss", "diss_paper", "gn_sum", "gs_act_sum", "gamma_t", "stick_power")}
    out.update(lost=e0 - t["etot"], e0=e0, contact_steps=t["nc"] * s, sliding_steps=t["sliding_fraction"] * s)
    out["err"] = out["diss"] / out["lost"] - 1
    out["err_all"] = (out["diss"] + out["stick_power"]) / out["lost"] - 1
    return out, r


checks = h.Checks("test_lammps_collision")
for vn in (0.05, 0.5, 2.0):
    r, res = collide(vn, 0.0, 2e-7)
    if not checks.check(r is not None, f"head-on v={vn}: run ({res.errors()[:1]})"):
        continue
    dt = 2e-7 * min(1.0, r["contact_steps"] / 60.0)
    r, res = collide(vn, 0.0, dt)
    print(f"head-on v={vn} m/s: dt = t_c/{r['contact_steps']:.0f}, KE lost {r['lost']:.6e} J "
          f"({r['lost'] / r['e0']:.3%} of KE), integral of dissipation {r['diss']:.6e} J, error {r['err']:+.3e}")
    checks.check(r["contact_steps"] >= 50, f"head-on v={vn}: dt <= t_c/50 ({r['contact_steps']:.0f} steps in contact)")
    checks.check(abs(r["err"]) < 0.005, f"head-on v={vn}: |integral/lost - 1| = {abs(r['err']):.2e} < 0.005")
    checks.check(r["sliding_steps"] == 0 and r["gs_act_sum"] == 0.0, f"head-on v={vn}: no sliding")

for damp in (0, 1):
    errs = []
    for dt in (1e-7, 5e-8):
        r, res = collide(0.5, 1.0, dt, damp=damp)
        if not checks.check(r is not None, f"oblique damping {damp} dt={dt}: run ({res.errors()[:1]})"):
            checks.done()
        print(f"oblique, damping {'on' if damp else 'off'}, dt={dt} (t_c/{r['contact_steps']:.0f}): KE lost "
              f"{r['lost']:.6e} J, integral {r['diss']:.6e} J (normal {r['gn_sum']:.4e}, sliding {r['gs_act_sum']:.4e}, "
              f"damping {r['gamma_t']:.3e}), error {r['err']:+.3e}, sliding in {r['sliding_steps']:.0f} of "
              f"{r['contact_steps']:.0f} contact steps")
        errs.append(r["err"])
        checks.check(r["gs_act_sum"] > 10 * r["gn_sum"] and r["sliding_steps"] > 0.9 * r["contact_steps"],
                     f"oblique damping {damp} dt={dt}: slides, sliding dominates the dissipation")
    checks.check(all(abs(e) < 1e-3 for e in errs),
                 f"oblique damping {damp}: |error| {max(abs(e) for e in errs):.2e} < 1e-3 at both dt")

r, res = collide(0.5, 0.025, 1e-7, damp=1)
if checks.check(r is not None, f"sticking: run ({res.errors()[:1]})"):
    print(f"oblique, sticking, damping on: KE lost {r['lost']:.6e} J, dissipation {r['diss']:.6e} J (damping "
          f"{r['gamma_t']:.3e}) + sticking-spring work {r['stick_power']:.3e} J, error {r['err_all']:+.3e}; sliding in "
          f"{r['sliding_steps']:.0f} of {r['contact_steps']:.0f} contact steps")
    checks.check(r["sliding_steps"] < 0.05 * r["contact_steps"] and r["gamma_t"] > 0,
                 "sticking: sticks in 95 % of the contact steps, tangential damping works")
    checks.check(abs(r["err_all"]) < 1e-3, f"sticking: |(dissipation + spring work)/lost - 1| = {abs(r['err_all']):.2e} < 1e-3")

r, res = collide(0.5, 1.0, 1e-7, gn=0.0)
if checks.check(r is not None, f"oblique elastic: run ({res.errors()[:1]})"):
    err = r["gs_act_sum"] / r["lost"] - 1
    print(f"oblique, gamman = 0: KE lost {r['lost']:.6e} J, integral of -F_t.v_t {r['gs_act_sum']:.6e} J "
          f"(error {err:+.2e}), Gamma_n integral {r['gn_sum']:.1e} J")
    checks.check(r["gn_sum"] == 0.0 and abs(err) < 1e-3,
                 f"oblique elastic: integral of -F_t.v_t = kinetic energy lost within 1e-3 ({err:+.2e})")
checks.done()
