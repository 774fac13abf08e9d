"""The every-step energy ledger of compute dissipation (keyword ledger, issue
25): the wrapper contact models that book it in LIGGGHTS' own force pass
(src/liggghts/ledger_models_liggghts.h) and the compute's cum_* / ledger_* /
fp_* columns. Truths that do not come from the ledger's code:

  forces   the wrappers replace the stock `hertz/stiffness` and `hertz` (with
           tangential history) under their own names: a run of the stock
           executable /usr/bin/liggghts and runs of liggghts-friction without
           and with `ledger yes` dump the same forces and torques, digit for
           digit (%.17g), and the ledger is not zero (the wrapper ran);
  rates    at a sample step the ledger's powers of the last force pass equal
           the sample pass's re-evaluation of the same contacts (its own law,
           core/contact_law.h) with the force pass's velocities (fp_*), to
           round-off; gn_sum etc. (full-step velocities) differ at O(dt);
  closure  a granular gas in a periodic box under gravity (216 grains,
           hertz/stiffness, sticking and sliding contacts): W_gravity -
           dissipated - sticking work - dK - dE_el, first order in dt (ratios of
           successive halvings within [1.8, 2.2]), |R| / dissipated < 3 % at
           dt = t_c/134;
  ranks    1 and 2 MPI ranks: the same cumulative ledger (relative 1e-9);
  restart  N/2 + N/2 in one process, or N/2 + write_restart, read_restart
           (a fresh process) + N/2: the same ledger (relative 1e-9; a run
           split changes LIGGGHTS' own trajectory, stock too, see test_restart);
           Debian's liggghts reads the restart file and continues identically;
  misuse   `ledger yes` with a model the wrappers do not cover (hooke/stiffness, or
           hertz/stiffness with rolling_friction epsd2), with limitForce on,
           or on a second compute: ERROR naming the compute, the keyword and
           the model.

    test_ledger.py forces|rates|closure|ranks|restart|misuse
"""
import math
import os
import shutil
import subprocess
import sys

import harness

D = harness.diss
STOCK = "/usr/bin/liggghts"
# the ledger's columns read here, by key
KEYS = ["cum_gn", "cum_gamma_t", "cum_gs_act", "cum_stick", "cum_diss", "cum_work_gravity", "cum_dkinetic",
        "cum_delastic", "cum_residual", "ledger_kinetic", "ledger_elastic", "ledger_steps", "ledger_gn_rate",
        "ledger_gamma_t_rate", "ledger_gs_act_rate", "ledger_stick_rate", "ledger_gs_rate", "fp_gn_sum",
        "fp_gamma_t", "fp_gs_act_sum", "fp_stick_power", "gn_sum", "gamma_t", "gs_act_sum", "stick_power", "gs_sum",
        "nc", "sliding_fraction"]
CUMULATIVE = ["cum_gn", "cum_gamma_t", "cum_gs_act", "cum_stick", "cum_work_gravity", "cum_dkinetic", "cum_delastic",
              "ledger_kinetic", "ledger_elastic"]

# 216 grains of 1 mm on a simple cubic lattice of 1 mm in a periodic box of
# 6 mm, deterministic velocities (|v_k| <= 0.4 m/s by grain id, the same on
# any rank count), gravity along -y; t_c ~ 1.3e-5 s
LAW = """fix m1 all property/global kn peratomtypepair 1 1e9
fix m2 all property/global kt peratomtypepair 1 5e8
fix m3 all property/global gamman peratomtypepair 1 1e8
fix m4 all property/global gammat peratomtypepair 1 5e7
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model {model} tangential history {extra}
pair_coeff * *
"""


def scene(model="hertz/stiffness", extra="", law=None):
    law = law if law is not None else LAW.format(model=model, extra=extra)
    if model == "hertz":
        law = law.replace("fix m1 all property/global kn peratomtypepair 1 1e9",
                          "fix m1 all property/global youngsModulus peratomtype 5e6\n"
                          "fix m6 all property/global poissonsRatio peratomtype 0.3")
        law = law.replace("fix m2 all property/global kt peratomtypepair 1 5e8\n", "")
        law = law.replace("fix m3 all property/global gamman peratomtypepair 1 1e8\n",
                          "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.7\n")
        law = law.replace("fix m4 all property/global gammat peratomtypepair 1 5e7\n", "")
    return f"""units si
atom_style sphere
atom_modify map array
boundary p p p
newton off
communicate single vel yes
region box block 0 0.006 0 0.006 0 0.006 units box
create_box 1 box
lattice sc 0.001
create_atoms 1 box
set group all diameter 0.001
set group all density 2500
{law}timestep ${{dt}}
neighbor 0.0002 bin
neigh_modify delay 0
fix grav all gravity 9.81 vector 0 -1 0
fix integ all nve/sphere
variable vx atom 0.4*sin(id*12.9898+1.0)
variable vy atom 0.4*sin(id*78.233+2.0)
variable vz atom 0.4*sin(id*37.719+3.0)
velocity all set v_vx v_vy v_vz
"""


def ledger_lines(every, keys=KEYS):
    """The compute and a print of its columns after the run."""
    vals = " ".join(f"{k} ${{p_{k}}}" for k in keys)
    var = "\n".join(f"variable p_{k} equal c_diss[{D(k)}]" for k in keys)
    return (f"compute diss all dissipation ledger yes every {every}\n", var + "\n", f'print "ledger {vals}"\n')


def run_scene(dt, steps, np=1, model="hertz/stiffness", every=None, exe=None, extra=""):
    comp, var, pr = ledger_lines(every or steps)
    script = (scene(model, extra) + comp + "thermo_modify format float %.17g\nthermo " + str(steps) + "\n" +
              f"run {steps}\n" + var + pr)
    res = harness.run(script, np=np, variables={"dt": dt}, exe=exe, packing=False)
    return res, res.printed("ledger")


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


def test_forces(c):
    """Stock executable vs the wrappers (ledger off and on): the dumped forces and torques."""
    if not os.path.exists(STOCK):
        print(f"SKIP {STOCK} not installed: forces compared with the ledger off only")
    steps = 3000
    dump = f"dump d all custom {steps // 3} forces.* id x y z vx vy vz fx fy fz tqx tqy tqz\n" \
           "dump_modify d sort id format \"%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n"
    texts = {}
    for name, exe, ledger in (("stock", STOCK, False), ("wrapper", None, False), ("wrapper+ledger", None, True)):
        if name == "stock" and not os.path.exists(STOCK):
            continue
        for model in ("hertz/stiffness", "hertz"):
            comp = "compute diss all dissipation ledger yes every 1000\nthermo_style custom step ke c_diss[%d]\n" % D(
                "cum_diss") if ledger else ""
            script = scene(model) + dump + comp + f"thermo 1000\nrun {steps}\n"
            res = harness.run(script, variables={"dt": 2e-7}, exe=exe, packing=False)
            if not c.check(res.returncode == 0, f"{name} {model}: runs ({res.errors()[:1]})"):
                continue
            texts[(name, model)] = [open(os.path.join(res.workdir, f"forces.{s}")).read().split("ITEM: ATOMS")[1]
                                    for s in (steps // 3, steps)]
            if ledger:
                cum = res.runs()[0]
                col = [k for k in cum if k not in ("Step", "KinEng")][0]
                c.check(cum[col][-1] > 0, f"{name} {model}: the wrapper booked the ledger (cum_diss {cum[col][-1]:.4g})")
            if name != "stock":
                c.check("Style collision" not in res.output, f"{name} {model}: no 'Style collision' warning")
    for model in ("hertz/stiffness", "hertz"):
        ref = texts.get(("stock", model)) or texts.get(("wrapper", model))
        for name in ("wrapper", "wrapper+ledger"):
            if (name, model) in texts and ref is not texts[(name, model)]:
                same = texts[(name, model)] == ref
                c.check(same, f"{model}: {name} dumps the same x, v, forces and torques as "
                              f"{'stock liggghts' if ('stock', model) in texts else 'the wrapper'} at steps "
                              f"{steps // 3}, {steps} (216 grains, %.17g)")


def test_rates(c):
    """The ledger's powers of the sample step's force pass against the sample pass's re-evaluation."""
    for model in ("hertz/stiffness", "hertz"):
        res, p = run_scene(1e-7, 4000, model=model)
        if not c.check(res.returncode == 0 and p, f"{model}: runs ({res.errors()[:1]})"):
            continue
        print(f"  {model}: nc {p['nc']:.0f}, sliding fraction {p['sliding_fraction']:.3f}")
        for led, fp, full in (("ledger_gn_rate", "fp_gn_sum", "gn_sum"), ("ledger_gamma_t_rate", "fp_gamma_t", "gamma_t"),
                              ("ledger_gs_act_rate", "fp_gs_act_sum", "gs_act_sum"),
                              ("ledger_stick_rate", "fp_stick_power", "stick_power")):
            r = rel(p[led], p[fp])
            scale = max(abs(p["ledger_gn_rate"]), abs(p["ledger_gs_act_rate"]))
            c.check(abs(p[led] - p[fp]) <= 1e-11 * scale,
                    f"{model}: {led} {p[led]:.12g} = {fp} {p[fp]:.12g} (rel {r:.2g}; |diff| / largest rate "
                    f"{abs(p[led] - p[fp]) / scale:.2g} <= 1e-11); {full} (v(t+dt)) {p[full]:.6g}, rel {rel(p[led], p[full]):.2g}")
        c.check(p["ledger_gs_act_rate"] > 0 and p["ledger_gamma_t_rate"] > 0 and p["ledger_stick_rate"] != 0,
                f"{model}: sliding, damping and sticking all present in the sample")
        c.check(rel(p["ledger_gs_rate"], p["gs_sum"]) < 0.05,
                f"{model}: ledger_gs_rate {p['ledger_gs_rate']:.6g} ~ gs_sum {p['gs_sum']:.6g} (|F_t||v_t|, v(t+dt))")


def test_closure(c):
    """Energy closure of the gas over 2 ms at dt, dt/2, dt/4, dt/8."""
    t_end = 2e-3
    out = []
    for dt in (4e-7, 2e-7, 1e-7, 5e-8):
        steps = int(round(t_end / dt))
        res, p = run_scene(dt, steps)
        if not c.check(res.returncode == 0 and p, f"dt {dt}: runs ({res.errors()[:1]})"):
            return
        closure = p["cum_work_gravity"] - p["cum_diss"] - p["cum_stick"] - p["cum_dkinetic"] - p["cum_delastic"]
        c.check(rel(closure, p["cum_residual"]) < 1e-9 or abs(closure - p["cum_residual"]) < 1e-12 * p["cum_diss"],
                f"dt {dt}: cum_residual {p['cum_residual']:.6g} is W - D - S - dK - dE {closure:.6g}")
        c.check(abs(p["cum_diss"] - p["cum_gn"] - p["cum_gamma_t"] - p["cum_gs_act"]) <= 1e-12 * p["cum_diss"],
                f"dt {dt}: cum_diss = cum_gn + cum_gamma_t + cum_gs_act")
        out.append((dt, p))
        print(f"  dt {dt:g} ({steps} steps): W_g {p['cum_work_gravity']:.6g} D {p['cum_diss']:.6g} (gn {p['cum_gn']:.4g}, "
              f"gamma_t {p['cum_gamma_t']:.4g}, gs_act {p['cum_gs_act']:.4g}) S {p['cum_stick']:.4g} "
              f"dK {p['cum_dkinetic']:.6g} dE {p['cum_delastic']:.4g} R {p['cum_residual']:.4g} "
              f"R/D {p['cum_residual'] / p['cum_diss']:.3g}")
    for (dt1, p1), (dt2, p2) in zip(out, out[1:]):
        ratio = p1["cum_residual"] / p2["cum_residual"]
        c.check(1.8 <= ratio <= 2.2, f"R(dt {dt1:g}) / R(dt {dt2:g}) = {ratio:.3f} in [1.8, 2.2] (first order)")
    dt, p = out[2]
    c.check(abs(p["cum_residual"]) < 0.03 * p["cum_diss"],
            f"dt {dt:g}: |R| / D = {abs(p['cum_residual']) / p['cum_diss']:.3g} < 3 %")
    c.check(p["cum_work_gravity"] != 0 and p["cum_dkinetic"] < 0, "gravity did work; the gas lost kinetic energy")


def test_ranks(c):
    """1 and 2 ranks, 3000 steps: the same cumulative ledger."""
    got = {}
    for np in (1, 2):
        res, p = run_scene(2e-7, 3000, np=np)
        if not c.check(res.returncode == 0 and p, f"np {np}: runs ({res.errors()[:1]})"):
            return
        got[np] = p
    worst = 0.0
    for k in CUMULATIVE:
        r = rel(got[1][k], got[2][k])
        worst = max(worst, r)
        c.check(r < 1e-9, f"{k}: np 1 {got[1][k]:.15g}, np 2 {got[2][k]:.15g} (rel {r:.2g} < 1e-9)")
    print(f"  largest relative difference {worst:.2g}")


def test_restart(c):
    """N/2 + N/2 in one process against N/2, write_restart, read_restart in a new process, N/2.

    The reference is the two runs in one process, not one run of N steps: the
    set-up of a second run changes LIGGGHTS' trajectory at round-off level (the
    stock executable too: its kinetic energy 1500 steps after the split differs
    by 7.6e-5 relative from one run's, growing as the gas is chaotic), and
    the restart reproduces that split exactly."""
    steps, dt = 3000, 2e-7
    comp, var, pr = ledger_lines(steps)
    ref = harness.run(scene() + comp + f"thermo {steps}\nrun {steps // 2}\nrun {steps // 2}\n" + var + pr,
                      variables={"dt": dt}, packing=False)
    whole = ref.printed("ledger")
    if not c.check(ref.returncode == 0 and whole, f"reference (two runs in one process) runs ({ref.errors()[:1]})"):
        return
    first = harness.run(scene() + comp + f"thermo {steps}\nrun {steps // 2}\nwrite_restart half.restart\n",
                        variables={"dt": dt}, packing=False)
    if not c.check(first.returncode == 0, f"first half runs ({first.errors()[:1]})"):
        return
    law = LAW.format(model="hertz/stiffness", extra="")
    second_script = f"""atom_modify map array
newton off
communicate single vel yes
read_restart {os.path.join(first.workdir, 'half.restart')}
{law}timestep ${{dt}}
neighbor 0.0002 bin
neigh_modify delay 0
fix grav all gravity 9.81 vector 0 -1 0
fix integ all nve/sphere
{comp}thermo {steps}
run {steps // 2}
{var}{pr}"""
    second = harness.run(second_script, variables={"dt": dt}, packing=False)
    p = second.printed("ledger")
    if not c.check(second.returncode == 0 and p, f"second half runs ({second.errors()[:1]})"):
        print(second.output[-3000:])
        return
    c.check(p["ledger_steps"] == whole["ledger_steps"] == steps,
            f"ledger_steps {p['ledger_steps']:.0f} = {whole['ledger_steps']:.0f} = {steps}")
    worst = 0.0
    for k in CUMULATIVE + ["cum_residual"]:
        r = rel(p[k], whole[k])
        worst = max(worst, r)
        c.check(r < 1e-9, f"{k}: two runs {whole[k]:.15g}, across the restart {p[k]:.15g} (rel {r:.2g} < 1e-9)")
    print(f"  largest relative difference {worst:.2g}")
    # the file (pair style hash, model names) is the stock style's: Debian's liggghts reads it and
    # continues exactly as liggghts-friction does
    if os.path.exists(STOCK):
        plain = second_script.replace(comp, "thermo_style custom step ke\nthermo_modify format float %.17g\n")
        plain = plain.replace(var, "").replace(pr, "")
        ke = {}
        for name, exe in (("stock", STOCK), ("wrapper", None)):
            r = harness.run(plain, variables={"dt": dt}, exe=exe, packing=False)
            ke[name] = r.runs()[0]["KinEng"] if r.returncode == 0 and r.runs() else None
        c.check(ke["stock"] is not None and ke["stock"] == ke["wrapper"],
                f"Debian's liggghts reads liggghts-friction's restart file and continues identically (KE {ke})")


def test_misuse(c):
    """ERRORs naming the compute, the keyword and the model."""
    cases = [
        ("hooke/stiffness", LAW.format(model="hooke/stiffness", extra=""),
         ["compute dissipation", "keyword 'ledger' of compute diss", "model hooke/stiffness tangential history"]),
        ("hertz/stiffness + epsd2",
         LAW.format(model="hertz/stiffness", extra="rolling_friction epsd2") +
         "fix m7 all property/global coefficientRollingFriction peratomtypepair 1 0.1\n",
         ["keyword 'ledger' of compute diss", "model hertz/stiffness tangential history", "rolling_friction epsd2"]),
        ("limitForce", LAW.format(model="hertz/stiffness", extra="limitForce on"),
         ["keyword 'ledger' of compute diss", "limitForce on"]),
    ]
    for name, law, needles in cases:
        script = scene(law=law) + "compute diss all dissipation ledger yes\nrun 10\n"
        res = harness.run(script, variables={"dt": 2e-7}, packing=False)
        err = " ".join(res.errors())
        c.check(res.returncode != 0 and all(n in err for n in needles), f"{name}: ERROR naming {needles}: {err[:400]}")
    script = scene() + ("compute diss all dissipation ledger yes\ncompute diss2 all dissipation ledger yes\nrun 10\n")
    res = harness.run(script, variables={"dt": 2e-7}, packing=False)
    err = " ".join(res.errors())
    c.check(res.returncode != 0 and "keeps the ledger already" in err, f"two ledgers: ERROR: {err[:300]}")
    script = scene() + "fix w all wall/gran model hertz/stiffness tangential history primitive type 1 yplane 0.0\n" \
                       "compute diss all dissipation ledger yes\nrun 10\n"
    res = harness.run(script, variables={"dt": 2e-7}, packing=False)
    c.check("fix w (wall/gran) is not in the ledger" in res.output, "a fix wall/gran: WARNING naming it")


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    c = harness.Checks(f"test_ledger {what}")
    tests = {"forces": test_forces, "rates": test_rates, "closure": test_closure, "ranks": test_ranks,
             "restart": test_restart, "misuse": test_misuse}
    for name, fn in tests.items():
        if what in (name, "all"):
            fn(c)
    c.done()


if __name__ == "__main__":
    main()
