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
import collision_checks as cc
import harness

# LIGGGHTS' contact law: hertz/stiffness, k_n 1e9, k_t 5e8, gamma_n ${gn}, no
# tangential damping, friction 0.3
CONTACT_LAW = """fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 ${gn}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz/stiffness tangential history tangential_damping off
pair_coeff * *
"""
KEYS = ["diss", "diss_paper", "sliding_fraction", "nc", "gn_sum", "gs_act_sum", "samples"]
SCRIPT = cc.script("communicate single vel yes", CONTACT_LAW, KEYS, "tangential_damping off")


def collide(vn, vt, dt, gn=3e8):
    res = harness.run(SCRIPT, variables=dict(vn=vn, vt=vt, dt=dt, nsteps=cc.steps(dt), gn=gn), timeout=300)
    if res.returncode != 0:
        return None, res
    return cc.totals(res, KEYS, dt), res


checks = harness.Checks("test_dissipation_collision")
cc.head_on(checks, collide)
cc.oblique(checks, collide, "normal {gn_sum:.4e}, sliding -F_t.v_t {gs_act_sum:.4e}, "
           "paper |F_t||v_t| form {diss_paper:.6e}")
# Elastic normal law: the paper's |F_t||v_t| is printed with -F_t.v_t (equal
# here: the slip keeps one direction).
cc.elastic(checks, collide, extra=", paper form {diss_paper:.6e} J")
checks.done()
