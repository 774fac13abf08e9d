"""The two-grain collision checks that the LIGGGHTS test
(test_dissipation_collision.py) and the LAMMPS one
(tests/lammps/test_lammps_collision.py) share: the scene, the reduction of
its energy window, and the head-on, oblique and elastic check sequences.

Each test keeps its engine's part of the script (ghost-velocity line,
contact law, compute options) and a collide(vn, vt, dt, ...) that runs it and
returns (totals(...) or None on a failed run, the harness.Result). The LAMMPS
tests import this module after lmp_harness, which puts tests/liggghts/ on the
path.
"""
import harness

T_END = 6e-4  # [s] long after the contact (t_c ~ 2e-5 s)

# Grains of 1 and 1.2 mm diameter, 2500 kg/m^3, centres 1.12 mm apart on x
# (a gap of 0.02 mm), approaching at ${vn} [m/s] along x with relative
# tangential velocity ${vt} [m/s] along y (each grain moving at half of both,
# in opposite directions).
GRAINS = """region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 box
create_atoms 1 single -0.00056 0 0 units box
create_atoms 1 single 0.00056 0 0 units box
set atom 1 diameter 0.001 density 2500
set atom 2 diameter 0.0012 density 2500
group a id 1
group b id 2
velocity a set $(v_vn/2) $(v_vt/2) 0 units box
velocity b set $(-v_vn/2) $(-v_vt/2) 0 units box
"""

# the compute dissipation columns of the window that are not rates: a fraction and counts
# (the means of the others are rates [W], which totals integrates)
_COUNTS = ("sliding_fraction", "nc", "samples")


def script(comm, contact_law, keys, compute_opts=""):
    """The collision script: `comm` the engine's line that sends ghost
    velocities, `contact_law` its pair_style block (gamma_n ${gn}), then a run
    of ${nsteps} steps of ${dt} sampled every step (harness.energy_window of the
    columns `keys`)."""
    return ("\nunits si\natom_style sphere\natom_modify map array\nboundary f f f\nnewton off\n" + comm + "\n" +
            GRAINS + contact_law + "timestep ${dt}\nneighbor 0.0002 bin\nfix integ all nve/sphere\n" +
            harness.energy_window(keys, compute_opts))


def steps(dt):
    """Steps of a run to T_END."""
    return int(round(T_END / dt))


def totals(res, keys, dt):
    """The energy window of a collision run (columns `keys`, as in script):
    the integral [J] of each rate column (mean x samples x dt, keyed by its
    name), e0 the kinetic energy (translation + rotation) at the start and lost
    = e0 - its value at the end [J], contact_steps and sliding_steps, and err =
    integral of diss / lost - 1."""
    table = res.runs(["step", "etot"] + keys)[0]
    t = {k: v[-1] for k, v in table.items()}
    e0 = table["etot"][0]
    s = t["samples"]
    out = {k: t[k] * s * dt for k in keys if k not in _COUNTS}
    # sliding_fraction is the mean over the samples with contacts (undefined, NaN, in the others)
    out.update(lost=e0 - t["etot"], e0=e0, contact_steps=t["nc"] * s,
               sliding_steps=t["sliding_fraction"] * t["nc"] * s)
    out["err"] = out["diss"] / out["lost"] - 1
    return out


def head_on(checks, collide):
    """Head-on, three impact velocities, dt <= t_c/50: the integral of the
    dissipation equals the kinetic energy lost within 0.5 %, no sliding."""
    for vn in (0.05, 0.5, 2.0):
        # dt from a first run's contact duration: at least 50 steps per contact
        r, res = collide(vn, 0.0, 2e-7)
        if not checks.check(r is not None, f"head-on v={vn}: run ({res.errors()[:1]})"):
            continue
        dt = 2e-7 * min(1.0, r["contact_steps"] / 60.0)
        r, res = collide(vn, 0.0, dt)
        print(f"head-on v={vn} m/s: dt = t_c/{r['contact_steps']:.0f}, KE lost {r['lost']:.6e} J "
              f"({r['lost'] / r['e0']:.3%} of KE), integral of dissipation {r['diss']:.6e} J, error {r['err']:+.3e}")
        checks.check(r["contact_steps"] >= 50,
                     f"head-on v={vn}: dt <= t_c/50 ({r['contact_steps']:.0f} steps in contact)")
        checks.check(abs(r["err"]) < 0.005, f"head-on v={vn}: |integral/lost - 1| = {abs(r['err']):.2e} < 0.005")
        checks.check(r["sliding_steps"] == 0 and r["gs_act_sum"] == 0.0, f"head-on v={vn}: no sliding")


def oblique(checks, collide, detail, tag="oblique", title="oblique", slides=False, **law):
    """Oblique with sliding (tangential velocity 2x normal), at two time steps:
    the integral of the dissipation equals the kinetic energy lost within
    0.1 %, and sliding (-F_t.v_t) dominates it; with `slides`, the contact
    also slides in 90 % of its steps. `detail`: the terms printed in the
    parenthesis (a format string of the totals); `tag` names the checks,
    `title` starts the printed line; `law`: collide's extra arguments."""
    errs = []
    for dt in (1e-7, 5e-8):
        r, res = collide(0.5, 1.0, dt, **law)
        if not checks.check(r is not None, f"{tag} dt={dt}: run ({res.errors()[:1]})"):
            checks.done()
        print(f"{title} dt={dt} (t_c/{r['contact_steps']:.0f}): KE lost {r['lost']:.6e} J, integral {r['diss']:.6e} J "
              f"({detail.format(**r)}), error {r['err']:+.3e}, sliding in {r['sliding_steps']:.0f} of "
              f"{r['contact_steps']:.0f} contact steps")
        errs.append(r["err"])
        if slides:
            checks.check(r["gs_act_sum"] > 10 * r["gn_sum"] and r["sliding_steps"] > 0.9 * r["contact_steps"],
                         f"{tag} dt={dt}: slides, sliding dominates the dissipation")
        else:
            checks.check(r["gs_act_sum"] > 10 * r["gn_sum"], f"{tag} dt={dt}: sliding dominates the dissipation")
    checks.check(all(abs(e) < 1e-3 for e in errs),
                 f"{tag}: |error| {max(abs(e) for e in errs):.2e} < 1e-3 at both dt")


def elastic(checks, collide, gamma_n="gamma_n", extra=""):
    """Elastic normal law (gamma_n = 0), oblique with sliding: the whole
    kinetic energy lost is the work of the sliding friction force, -F_t.v_t,
    within 0.1 %. `gamma_n`: the law's name for it in the printed line,
    `extra`: a format string of the totals appended to that line."""
    r, res = collide(0.5, 1.0, 1e-7, gn=0.0)
    if checks.check(r is not None, f"oblique elastic: run ({res.errors()[:1]})"):
        err = r["gs_act_sum"] / r["lost"] - 1
        print(f"oblique, {gamma_n} = 0: KE lost {r['lost']:.6e} J, integral of -F_t.v_t {r['gs_act_sum']:.6e} J "
              f"(error {err:+.2e}), Gamma_n integral {r['gn_sum']:.1e} J" + extra.format(**r))
        checks.check(r["gn_sum"] == 0.0 and abs(err) < 1e-3,
                     f"oblique elastic: integral of -F_t.v_t = kinetic energy lost within 1e-3 ({err:+.2e})")
