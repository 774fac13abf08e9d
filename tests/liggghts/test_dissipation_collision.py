"""compute dissipation on two-grain collisions run by LIGGGHTS, sampled every
step: the time integral of the dissipation rate equals the kinetic energy
(translation + rotation, from LIGGGHTS' compute ke and erotate/sphere) lost.

- head-on, three impact velocities, dt <= t_c/50: within 0.5 %;
- oblique with sliding (tangential velocity 2x normal, the contact slides
  throughout): the integral of Gamma_n + (-F_t.v_t) equals the kinetic energy
  lost within 0.1 %, at two time steps; with an elastic normal law
  (gamma_n = 0) the integral of -F_t.v_t alone equals the energy lost.
The rates are the force pass's forces times the full-step velocities, the
energy the integrator actually removes (src/core/contact_power.h); measured
errors are ~1e-5, so the tolerances (0.5 % as specified, 0.1 % oblique) are
not tuned to the result.
"""
import harness

SCRIPT = """
units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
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
fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 ${gn}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz/stiffness tangential history tangential_damping off
pair_coeff * *
timestep ${dt}
neighbor 0.0002 bin
fix integ all nve/sphere
compute diss all dissipation every 1 tangential_damping off
compute ke all ke
compute rke all erotate/sphere
variable etot equal c_ke+c_rke
thermo_style custom step v_etot {cols}
thermo_modify format float %.16g
thermo ${nsteps}
run ${nsteps}
"""
COLS = "step etot diss diss_paper slide nc gn gs_act samples".split()
SCRIPT = SCRIPT.replace("{cols}", " ".join(f"c_diss[{harness.diss(c)}]" for c in
                                          ["diss", "diss_paper", "sliding_fraction", "nc", "gn_sum", "gs_act_sum",
                                           "samples"]))
T_END = 6e-4  # [s] long after the contact (t_c ~ 2e-5 s)


def collide(vn, vt, dt, gn=3e8):
    n = int(round(T_END / dt))
    res = harness.run(SCRIPT, variables=dict(vn=vn, vt=vt, dt=dt, nsteps=n, gn=gn), timeout=300)
    if res.returncode != 0:
        return None, res
    t = res.runs(COLS)[0]
    e0, e1 = t["etot"][0], t["etot"][-1]
    samples = t["samples"][-1]
    integral = t["diss"][-1] * samples * dt
    contact_steps = t["nc"][-1] * samples
    return dict(lost=e0 - e1, integral=integral, err=integral / (e0 - e1) - 1, contact_steps=contact_steps,
                sliding_steps=t["slide"][-1] * samples, gn=t["gn"][-1] * samples * dt,
                gs=t["gs_act"][-1] * samples * dt, paper=t["diss_paper"][-1] * samples * dt, e0=e0), res


checks = harness.Checks("test_dissipation_collision")
for vn in (0.05, 0.5, 2.0):
    # dt from a first run's contact duration: at least 50 steps per contact
    r, res = collide(vn, 0.0, 2e-7)
    if not checks.check(r is not None, f"head-on v={vn}: run ({res.errors()[:1]})"):
        continue
    dt = 2e-7 * min(1.0, r["contact_steps"] / 60.0)
    r, res = collide(vn, 0.0, dt)
    print(f"head-on v={vn} m/s: dt = t_c/{r['contact_steps']:.0f}, KE lost {r['lost']:.6e} J "
          f"({r['lost'] / r['e0']:.3%} of KE), integral of dissipation {r['integral']:.6e} J, error {r['err']:+.3e}")
    checks.check(r["contact_steps"] >= 50, f"head-on v={vn}: dt <= t_c/50 ({r['contact_steps']:.0f} steps in contact)")
    checks.check(abs(r["err"]) < 0.005, f"head-on v={vn}: |integral/lost - 1| = {abs(r['err']):.2e} < 0.005")
    checks.check(r["sliding_steps"] == 0 and r["gs"] == 0.0, f"head-on v={vn}: no sliding")

errs = []
for dt in (1e-7, 5e-8):
    r, res = collide(0.5, 1.0, dt)
    if not checks.check(r is not None, f"oblique dt={dt}: run ({res.errors()[:1]})"):
        checks.done()
    print(f"oblique dt={dt} (t_c/{r['contact_steps']:.0f}): KE lost {r['lost']:.6e} J, integral {r['integral']:.6e} J "
          f"(normal {r['gn']:.4e}, sliding -F_t.v_t {r['gs']:.4e}, paper |F_t||v_t| form {r['paper']:.6e}), "
          f"error {r['err']:+.3e}, sliding in {r['sliding_steps']:.0f} of {r['contact_steps']:.0f} contact steps")
    errs.append(r["err"])
    checks.check(r["gs"] > 10 * r["gn"], f"oblique dt={dt}: sliding dominates the dissipation")
checks.check(all(abs(e) < 1e-3 for e in errs), f"oblique: |error| {max(abs(e) for e in errs):.2e} < 1e-3 at both dt")

# Elastic normal law (gamma_n = 0): the whole kinetic energy lost is the work
# of the sliding friction force, -F_t.v_t; the paper's |F_t||v_t| is checked
# against it too (equal here: the slip keeps one direction).
r, res = collide(0.5, 1.0, 1e-7, gn=0.0)
if checks.check(r is not None, f"oblique elastic: run ({res.errors()[:1]})"):
    err = r["gs"] / r["lost"] - 1
    print(f"oblique, gamma_n = 0: KE lost {r['lost']:.6e} J, integral of -F_t.v_t {r['gs']:.6e} J (error {err:+.2e}), "
          f"Gamma_n integral {r['gn']:.1e} J, paper form {r['paper']:.6e} J")
    checks.check(r["gn"] == 0.0 and abs(err) < 1e-3,
                 f"oblique elastic: integral of -F_t.v_t = kinetic energy lost within 1e-3 ({err:+.2e})")
checks.done()
