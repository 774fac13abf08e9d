"""Hard cases (CTest label `hard`): every case either completes with finite,
physically sane output, or stops with an ERROR/WARNING that names the cause.

    test_hard.py CASE        (CASE: see CASES at the bottom; one CTest test each)

Each case builds a small cell with inputs/in.shear's stages, shears it for a
pre-strain, then measures a window with compute dissipation sampled every
step and the wall stresses averaged every step:
- wall stress: <sigma_top>/P and <sigma_bottom>/P over the window;
- energy balance: wall work (fix pressure/wall column 8) = integral of the
  dissipation + sticking-spring work + change of kinetic and Hertz elastic
  energy, as in test_dissipation_shear (an identity of the discrete dynamics
  up to O(dt^2): 1 % tolerance);
- no NaN anywhere in the printed values.
The assertions of each case are stated in its function.
"""
import math
import os
import re
import subprocess
import sys
import threading
import time

import cells
import harness

D = harness.diss
W = harness.wall
BASE = cells.HARD  # the quasistatic and stiffness cases' soft cell is cells.HARD_SOFT

WINDOW_KEYS = [("work", W("work")), ("ekin", "v_ekin"), ("elastic", f"c_diss[{D('last_elastic')}]"),
               ("samples", f"c_diss[{D('samples')}]"), ("gap", W("gap"))]
END_KEYS = WINDOW_KEYS + [(c, f"c_diss[{D(c)}]") for c in
                          ("diss", "stick_power", "gn_sum", "gs_sum", "gs_act_sum", "mu7_of_means", "mu6_of_means",
                           "mu_n", "mu_s", "Z", "phi", "I", "gammadot", "sliding_fraction", "detached_fraction")] + \
    [("sig_top", "f_sum[1]"), ("sig_bot", "f_sum[2]"), ("tau", "f_sum[3]")]


def script(window_strain, compute_opts="", mid="", before="", after=""):
    """Pack, shear the variable `strain`, then a window of `window_strain` (split in two
    halves around `mid`, LIGGGHTS commands run between them, e.g. a step)."""
    keys = " ".join(k for _, k in WINDOW_KEYS)
    end = " ".join(k for _, k in END_KEYS)
    return f"""
include ${{inputs}}/shear_params.lmp
include ${{inputs}}/shear_pack.lmp
include ${{inputs}}/shear_start.lmp
run ${{nshear}}
variable nwin equal ceil({window_strain}*{W("gap")}/(2*${{Vw}}*${{dt}}))
variable nhalf equal floor(v_nwin/2)
{before}
compute diss flow dissipation wall walls every 1 start $(step+1) {compute_opts}
compute ke flow ke
compute rke flow erotate/sphere
variable ekin equal c_ke+c_rke
fix sum all ave/time 1 1 1 {W("sigma_top")} {W("sigma_bottom")} {W("shear")} ave running
thermo_style custom step {keys}
thermo_modify format float %.17g
thermo 1
run 1
thermo $(ceil(v_nwin/200))
run $(v_nhalf-1)
{mid}
run $(v_nwin-v_nhalf)
thermo_style custom step {end}
run 0
print "window steps $(v_nwin)"
{after}
"""


class Window:
    """The measured window of one run (or its failure)."""

    def __init__(self, res, variables, extra_runs=0):
        self.res = res
        self.vars = variables
        self.ok = res.returncode == 0
        self.errors = res.errors()
        self.warnings = [l for l in res.output.splitlines() if l.startswith("WARNING")]
        self.v = {}
        if not self.ok:
            return
        tables = res.runs()
        t0 = res.runs(["step"] + [n for n, _ in WINDOW_KEYS])[-4 - extra_runs]
        t1 = res.runs(["step"] + [n for n, _ in END_KEYS])[-1]
        start = {c: v[0] for c, v in t0.items()}
        start["elastic"] = t0["elastic"][1]  # the compute's first sample, one step in
        end = {c: v[-1] for c, v in t1.items()}
        dt = self._dt()
        n = end["samples"]
        work = end["work"] - start["work"]
        self.v = dict(end)
        self.v.update(work=work, diss_int=end["diss"] * n * dt, stick_int=end["stick_power"] * n * dt,
                      d_kin=end["ekin"] - start["ekin"], d_el=end["elastic"] - start["elastic"])
        self.v["balance"] = (self.v["diss_int"] + self.v["stick_int"] + self.v["d_kin"] + self.v["d_el"]) / work - 1 \
            if work else float("nan")
        P = self._var("P")
        self.v["sig_top_P"] = end["sig_top"] / P
        self.v["sig_bot_P"] = end["sig_bot"] / P
        self.v["mu_wall"] = end["tau"] / end["sig_top"]
        gaps = [g for t in tables[-3:-1] for g in t.get("walls[5]", [])]
        self.v["gap_pp_over_d"] = (max(gaps) - min(gaps)) / self._var("d") if gaps else float("nan")

    def _dt(self):
        for line in self.res.output.splitlines():
            if line.startswith("in.shear: N "):
                parts = line.split()
                return float(parts[parts.index("dt") + 1])
        raise RuntimeError("no dt line")

    def _var(self, name):
        return float(self.vars[name])

    def finite(self):
        return self.ok and all(isinstance(x, float) and math.isfinite(x) for x in self.v.values())

    def summary(self):
        if not self.ok:
            return f"exit {self.res.returncode}: {self.errors[:1]}"
        keys = ("sig_top_P", "sig_bot_P", "balance", "mu7_of_means", "mu6_of_means", "mu_wall", "phi", "Z", "I",
                "gn_sum", "gs_sum", "detached_fraction", "gap_pp_over_d")
        return ", ".join(f"{k} {self.v[k]:.4g}" for k in keys)


def measure(overrides, pre_strain, window_strain, np=1, extra_runs=0, **kw):
    variables = dict(BASE, **overrides, strain=pre_strain)
    variables.setdefault("P", 1000)
    variables.setdefault("d", 1e-3)
    res = harness.run(script(window_strain, **kw), np=np, variables=variables, timeout=1500)
    w = Window(res, variables, extra_runs)
    print(f"{overrides}: {w.summary()}", flush=True)
    if w.warnings:
        print("  warnings:", w.warnings[:3])
    return w


def sane(c, w, what, wall_tol=0.05, balance_tol=0.01):
    """The common physical checks of a completed window."""
    c.check(w.ok and w.finite(), f"{what}: completed, every value finite ({w.summary()[:120]})")
    if not w.finite():
        return
    c.check(abs(w.v["sig_top_P"] - 1) < wall_tol, f"{what}: <sigma_top>/P = {w.v['sig_top_P']:.4f} within {wall_tol}")
    c.check(abs(w.v["balance"]) < balance_tol, f"{what}: energy balance {w.v['balance']:+.2e} within {balance_tol}")


# ---- the cases ---------------------------------------------------------------

def case_quasistatic(c):
    """I = 1e-4 (soft grains, stiffness 1e2, to afford the strain): the servo
    must not ring. Over 0.02 strain (~200 t_P) the wall stress averages to P
    within 3 % and the gap's peak-to-peak excursion stays below 0.05 d~
    (ringing of the piston would show as a gap oscillation of the order of
    the overlap scale times the wall's travel)."""
    w = measure(dict(I=1e-4, stiff=1e2), 0.01, 0.02)
    sane(c, w, "I=1e-4", wall_tol=0.03)
    if w.finite():
        c.check(w.v["gap_pp_over_d"] < 0.05, f"I=1e-4: gap peak-to-peak {w.v['gap_pp_over_d']:.4f} d~ < 0.05 d~")
        c.check(w.v["I"] < 1e-3, f"I=1e-4: measured I {w.v['I']:.2e} stays quasi-static (< 1e-3)")


def case_rapid(c):
    """I = 3: strong dilation, a grain gas (phi ~ 0.2). Either the run
    completes with the walls still confining the grains (wall stress averaged
    over a window of 200 strain, ~65 t_P, within 15 % of P: the gas sloshes
    between the walls over tens of t_P, so the window is long and the
    tolerance wide; finite values) or it stops with an ERROR of fix
    pressure/wall or compute dissipation naming the cause (a grain escaping
    through a wall, the wall reaching the box top)."""
    w = measure(dict(I=3.0), 20.0, 200.0, compute_opts="")
    if w.ok:
        sane(c, w, "I=3", wall_tol=0.15, balance_tol=0.02)
        c.check(w.v["phi"] < 0.5, f"I=3: dilated (phi {w.v['phi']:.3f} < 0.5)")
    else:
        c.check(any("fix pressure/wall" in e or "compute dissipation" in e for e in w.errors),
                f"I=3: stopped with a named error: {w.errors[:1]}")


def case_friction(c):
    """mu_p = 0: no sliding dissipation at all (sums of |F_t||v_t| and -F_t.v_t
    exactly 0), the balance closes with viscous dissipation alone; mu_p = 1:
    completes and closes."""
    w = measure(dict(I=0.1, mu_p=0.0), 1.0, 1.0)
    sane(c, w, "mu_p=0")
    if w.finite():
        c.check(w.v["gs_sum"] == 0.0 and w.v["gs_act_sum"] == 0.0 and w.v["mu_s"] == 0.0,
                f"mu_p=0: sliding dissipation exactly 0 ({w.v['gs_sum']}, {w.v['gs_act_sum']})")
    w1 = measure(dict(I=0.1, mu_p=1.0), 1.0, 1.0)
    sane(c, w1, "mu_p=1")
    if w.finite() and w1.finite():
        c.check(w1.v["mu7_of_means"] > w.v["mu7_of_means"],
                f"friction rises with mu_p: mu {w.v['mu7_of_means']:.3f} (mu_p 0) < {w1.v['mu7_of_means']:.3f} (mu_p 1)")


def case_elastic(c):
    """gamma_n = 0 (elastic grains): no normal dissipation (sum of Gamma_n
    exactly 0); sliding alone dissipates the wall work (balance closes)."""
    w = measure(dict(I=0.1, gstar=0.0), 1.0, 1.0)
    sane(c, w, "gamma_n=0")
    if w.finite():
        c.check(w.v["gn_sum"] == 0.0 and w.v["mu_n"] == 0.0, f"gamma_n=0: Gamma_n exactly 0 ({w.v['gn_sum']})")


def case_limitforce(c):
    """Heavy damping (gamma* = 20) where the normal force turns attractive at
    the end of contacts: limitForce off (LIGGGHTS' default, the paper's law)
    and on, the compute told the same with its keyword. Both close the energy
    balance (the compute accounts the clipped force as non-elastic); reports
    Gamma_n and mu of both."""
    off = measure(dict(I=0.1, gstar=20.0, limitForce="off"), 1.0, 1.0, compute_opts="limitForce off")
    sane(c, off, "gamma*=20, limitForce off")
    on = measure(dict(I=0.1, gstar=20.0, limitForce="on"), 1.0, 1.0, compute_opts="limitForce on")
    sane(c, on, "gamma*=20, limitForce on")
    if off.finite() and on.finite():
        print(f"limitForce off -> on: mu {off.v['mu7_of_means']:.4f} -> {on.v['mu7_of_means']:.4f}, "
              f"mu_n {off.v['mu_n']:.4f} -> {on.v['mu_n']:.4f}, phi {off.v['phi']:.4f} -> {on.v['phi']:.4f}")


def case_timestep(c):
    """dt = 0.5 t_c: beyond the stability of the integration (collisions create
    energy): with `timestep_check error` compute dissipation stops at setup
    with an ERROR naming the timestep; by default it WARNs (naming the keyword
    that makes it an ERROR) and the run goes on to blow up, stopped by fix
    pressure/wall's own check. dt = 0.15 t_c: a WARNING (coarser than t_c/10),
    the run completes with finite output."""
    w = measure(dict(I=0.1), 0.2, 0.2, before="timestep $(10*v_dt)",
                compute_opts="timestep_check error")  # 10 x 0.05 t_c
    c.check(not w.ok and any("compute dissipation" in e and "timestep" in e and "stability" in e for e in w.errors),
            f"dt = 0.5 t_c, timestep_check error: stopped with {w.errors[:1]}")
    w = measure(dict(I=0.1), 0.2, 0.2, before="timestep $(10*v_dt)")
    c.check(any("beyond the stability" in x and "timestep_check error" in x for x in w.warnings),
            f"dt = 0.5 t_c, by default: a WARNING naming timestep_check ({w.warnings[:1]})")
    # (the window's energy balance is not asserted here: it is computed with the scene's dt)
    w = measure(dict(I=0.1), 0.5, 0.5, before="timestep $(3*v_dt)")  # 0.15 t_c
    c.check(any("coarser than t_c/10" in x for x in w.warnings), f"dt = 0.15 t_c: warned ({w.warnings[:1]})")
    c.check(w.ok and w.finite(), f"dt = 0.15 t_c: completed with finite values ({w.summary()[:100]})")


def case_stiffness(c):
    """Very stiff grains ((k_n/P)^(2/3) = 1e5, overlaps ~1e-5 d) and very soft
    ones (1e2, overlaps ~1e-2 d): both complete, hold P and close the balance."""
    w = measure(dict(I=0.3, stiff=1e5, tcomp=8), 1.0, 2.0)
    sane(c, w, "stiffness 1e5", wall_tol=0.08, balance_tol=0.02)
    w = measure(dict(I=0.1, stiff=1e2), 1.0, 1.0)
    sane(c, w, "stiffness 1e2")


def case_geometry(c):
    """Strong polydispersity (diameters 0.5 and 1.5 d~, size ratio 3), a cell
    only 3 d~ wide in z, walls 0.6 d~ thick (a single sparse layer of wall
    grains): each completes sane, or the thin wall stops with the fix's
    escape ERROR."""
    w = measure(dict(I=0.1, spread=0.5), 1.0, 1.0)
    sane(c, w, "spread 0.5")
    w = measure(dict(I=0.1, zwidth=3, N=300), 1.0, 1.0)
    sane(c, w, "3 d~ wide in z", wall_tol=0.08)
    w = measure(dict(I=0.1, wthick=0.6), 1.0, 1.0)
    if w.ok:
        sane(c, w, "walls 0.6 d~ thick")
    else:
        c.check(any("fix pressure/wall" in e for e in w.errors), f"walls 0.6 d~ thick: named error {w.errors[:1]}")


def case_steps(c):
    """A pressure step (P -> 2P) and, in another run, a wall-speed step
    (V -> 2V) in the middle of the window, through equal-style variables of
    fix pressure/wall (as a user would script them). After 1/8 of the window
    (~2.5 t_P) of transient: the top wall's stress averaged over the rest is
    2P within 3 % (the servo's set point; the statistical error of such an
    average is ~0.5 %); after the speed step the layer's velocity-profile shear
    rate is 1.5 .. 2.5 times its value before (it is a flow response, not the
    imposed wall speed) and the flow dilates (phi falls)."""
    refix = "unfix walls\nfix walls all pressure/wall bottom bot top top pressure {p} vx {v}\n"
    before = ("variable Pnow equal ${P}*(1+(step>=$(step+v_nhalf)))\n" + refix.format(p="v_Pnow", v="${vwall}"))
    mid = (f"run $(floor(v_nwin/8))\nfix sum2 all ave/time 1 1 1 {W('sigma_top')} ave running\n")
    after = 'print "pstep after $(f_sum2/v_P)"'
    w = measure(dict(I=0.1), 1.0, 2.0, before=before, mid=mid, after=after, extra_runs=1)
    if c.check(w.ok, f"pressure step: completed ({w.errors[:1]})"):
        s2 = w.res.printed("pstep")["after"]
        c.check(abs(s2 / 2 - 1) < 0.03, f"pressure step: <sigma_top> after the step {s2:.4f} P (target 2 P)")
    G = D("gammadot_profile")
    before = ("variable Vnow equal ${vwall}*(1+(step>=$(step+v_nhalf)))\n" + refix.format(p="${P}", v="v_Vnow") +
              "compute d1 flow dissipation wall walls every 10 start $(step+1)\n")
    mid = (f'print "vstep before $(c_d1[{G}]) phi_before $(c_d1[{D("phi")}])"\nuncompute d1\nrun $(floor(v_nwin/8))\n'
           "compute d2 flow dissipation wall walls every 10 start $(step+1)\n")
    after = f'print "vstep after $(c_d2[{G}]) phi_after $(c_d2[{D("phi")}])"'
    w = measure(dict(I=0.1), 1.0, 2.0, before=before, mid=mid, after=after, extra_runs=1)
    if c.check(w.ok, f"speed step: completed ({w.errors[:1]})"):
        p = w.res.printed("vstep")
        r = p.get("after", 0) / p.get("before", 1)
        c.check(1.5 < r < 2.5, f"speed step: profile shear rate {p.get('before')} -> {p.get('after')} /s "
                               f"(ratio {r:.3f})")
        c.check(p.get("phi_after", 1) < p.get("phi_before", 0),
                f"speed step: the flow dilates (phi {p.get('phi_before')} -> {p.get('phi_after')})")


def case_long(c):
    """A long run: 1e6 steps of a 200-grain cell (soft grains, I = 0.1, ~800
    strain units) in 4 quarters, each with its own compute. No drift: the
    quarters' mu (Eq. 7) and phi agree with their mean within 4 standard
    errors (the std error of a quarter from the compute's in-time std over the
    number of independent samples, taken as one per 0.1 strain). No memory
    growth: the process' resident memory at the end is within 2 MB of its
    value after the first quarter."""
    body = """
include ${inputs}/shear_params.lmp
include ${inputs}/shear_pack.lmp
include ${inputs}/shear_start.lmp
run ${nshear}
thermo 250000
"""
    for q in range(4):
        body += f"""compute q{q} flow dissipation wall walls every 100 start $(step+1)
thermo_style custom step c_q{q}[{D('mu7_of_means')}] c_q{q}[{D('phi')}] c_q{q}[{D('phi', True)}] c_q{q}[{D('mu7', True)}] c_q{q}[{D('samples')}]
run 250000
print "quarter{q} mu $(c_q{q}[{D('mu7_of_means')}]) phi $(c_q{q}[{D('phi')}]) phi_std $(c_q{q}[{D('phi', True)}]) mu_std $(c_q{q}[{D('mu7', True)}]) strain $(250000*v_dt*2*v_Vw/{W('gap')})"
print "memory-mark {q}"
uncompute q{q}
"""
    variables = dict(BASE, N=200, stiff=1e2, I=0.1, strain=5)
    workdir = None
    rss = {}

    # sample the LIGGGHTS process' resident memory while it runs
    workdir = harness.tmpdir(prefix="long-")
    stop = threading.Event()

    def watch():
        while not stop.is_set():
            try:
                out = subprocess.run(["pgrep", "-f", f"liggghts-friction -in in.test"], stdout=subprocess.PIPE,
                                     text=True, errors="replace").stdout.split()
                log = os.path.join(workdir, "log.test")
                # output lines only (the log also echoes the print commands)
                text = open(log, errors="replace").read() if os.path.exists(log) else ""
                marks = len(re.findall(r"^memory-mark \d+$", text, re.M))
                for pid in out:
                    with open(f"/proc/{pid}/status") as f:
                        for line in f:
                            if line.startswith("VmRSS"):
                                rss.setdefault(marks, []).append(int(line.split()[1]))
            except (OSError, ValueError):
                pass
            time.sleep(0.5)

    th = threading.Thread(target=watch, daemon=True)
    th.start()
    t0 = time.time()
    res = harness.run(body, np=1, variables=variables, workdir=workdir, timeout=1500)
    stop.set()
    if not c.check(res.returncode == 0, f"1e6 steps completed in {time.time() - t0:.0f} s ({res.errors()[:1]})"):
        return
    qs = []
    for q in range(4):
        p = res.printed(f"quarter{q}")
        qs.append(p)
    mus = [q["mu"] for q in qs]
    phis = [q["phi"] for q in qs]
    for name, vals, stdkey in (("mu", mus, "mu_std"), ("phi", phis, "phi_std")):
        m = sum(vals) / 4
        se = [q[stdkey] / math.sqrt(q["strain"] / 0.1) for q in qs]
        worst = max(abs(v - m) / s for v, s in zip(vals, se))
        c.check(worst < 4, f"no drift of {name}: quarters {['%.4f' % v for v in vals]}, worst {worst:.2f} std errors")
    first = max(rss.get(1, [0]))
    last = max(rss.get(4, rss.get(3, [0])))
    c.check(first > 0 and last - first < 2048, f"memory: RSS {first} kB after quarter 1, {last} kB at the end")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    name = sys.argv[1]
    checks = harness.Checks(f"test_hard {name}")
    CASES[name](checks)
    checks.done()
