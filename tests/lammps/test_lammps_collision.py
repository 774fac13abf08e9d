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
import collision_checks as cc  # tests/liggghts/, on the path through lmp_harness

KEYS = ["diss", "diss_paper", "sliding_fraction", "nc", "gn_sum", "gs_act_sum", "gamma_t", "stick_power", "samples"]
# gammat NULL (= gamman/2), tangential damping on with ${damp} = 1
CONTACT_LAW = "pair_style gran/hertz/history 1e9 5e8 ${gn} NULL 0.3 ${damp}\npair_coeff * *\n"
SCRIPT = cc.script("comm_modify vel yes", CONTACT_LAW, KEYS)


def collide(vn, vt, dt, gn=3e8, damp=0):
    r = h.run(SCRIPT, variables=dict(vn=vn, vt=vt, dt=dt, nsteps=cc.steps(dt), gn=gn, damp=damp), timeout=300)
    if r.returncode != 0:
        return None, r
    out = cc.totals(r, KEYS, dt)
    out["err_all"] = (out["diss"] + out["stick_power"]) / out["lost"] - 1
    return out, r


checks = h.Checks("test_lammps_collision")
cc.head_on(checks, collide)

for damp in (0, 1):
    cc.oblique(checks, collide, "normal {gn_sum:.4e}, sliding {gs_act_sum:.4e}, damping {gamma_t:.3e}",
               tag=f"oblique damping {damp}", title=f"oblique, damping {'on' if damp else 'off'},", slides=True,
               damp=damp)

r, res = collide(0.5, 0.025, 1e-7, damp=1)
if checks.check(r is not None, f"sticking: run ({res.errors()[:1]})"):
    print(f"oblique, sticking, damping on: KE lost {r['lost']:.6e} J, dissipation {r['diss']:.6e} J (damping "
          f"{r['gamma_t']:.3e}) + sticking-spring work {r['stick_power']:.3e} J, error {r['err_all']:+.3e}; sliding in "
          f"{r['sliding_steps']:.0f} of {r['contact_steps']:.0f} contact steps")
    checks.check(r["sliding_steps"] < 0.05 * r["contact_steps"] and r["gamma_t"] > 0,
                 "sticking: sticks in 95 % of the contact steps, tangential damping works")
    checks.check(abs(r["err_all"]) < 1e-3, f"sticking: |(dissipation + spring work)/lost - 1| = {abs(r['err_all']):.2e} < 1e-3")

cc.elastic(checks, collide, "gamman")
checks.done()
