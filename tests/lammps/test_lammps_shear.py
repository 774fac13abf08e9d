"""compute dissipation and fix pressure/wall on LAMMPS in steady shear of a
small cell (inputs/lammps/, 600 grains, I = 0.1), the LIGGGHTS suite's
standards (tests/liggghts/test_dissipation_shear.py, test_wall_servo.py):

- rank invariance: from one restart file, the first sample's sums on 1, 2 and
  4 MPI ranks agree to 1e-10 relative (each contact counted once);
- energy balance: over a window of 4 strain, the work of the walls (f_ID[8])
  equals the integral of the dissipation plus the sticking-spring work plus
  the change of kinetic and elastic energy within 1 %; Eq. 6 within 2 % of
  Eq. 7; |F_t||v_t| >= -F_t.v_t;
- the servo holds P: over the window, the mean normal stress on the top wall
  that LAMMPS itself sums (compute reduce sum fy over the wall grains) is P
  within 1 %, and equals the fix's column [1] at every step;
- the running statistics continue across write_restart / read_restart.
"""
import os

import lmp_harness as h
import rank_checks  # tests/liggghts/, on the path through lmp_harness

WINDOW = 4.0
CELL = h.CELL
D = h.diss
CONTINUE = h.CONTINUE_HEAD + """compute diss flow dissipation wall walls every 1 start $(step+1)
compute ke flow ke
compute rke flow erotate/sphere
variable ekin equal c_ke+c_rke
{body}
"""
checks = h.Checks("test_lammps_shear")
prep, pv, base = h.prepare(CELL, np=2)
if not checks.check(prep.returncode == 0, f"prepare: exit {prep.returncode} {prep.errors()[:1]}"):
    checks.done()


def cont(np, body, restart=base):
    return h.run(CONTINUE.format(restart=restart, vw=repr(pv["Vw"]), body=body), np=np, variables=dict(CELL),
                 timeout=600)


# ---- rank invariance of one sample
rank_checks.rank_invariance(checks, cont, sliding=True)

# ---- the running statistics survive a restart: 200 + 200 sampled steps in one
# run vs. the second 200 from the restart file written in the middle (1 rank)
STAT_COLS = [f"c_diss[{D(c)}]" for c in ("diss", "sigma_yy", "mu7", "Z", "samples", "corr_lhs")] + \
            [f"c_diss[{D('diss', std=True)}]"]
stat_out = "thermo_style custom step " + " ".join(STAT_COLS) + "\nthermo_modify format float %.17g\nthermo 100\n"
a = cont(1, stat_out + f"run 200\n{h.WRITE_RESTART} mid.restart\nrun 200\n")
if checks.check(a.returncode == 0, f"statistics restart: first run ({a.errors()[:1]})"):
    b = cont(1, stat_out + "run 200\n", restart=os.path.join(a.workdir, "mid.restart"))
    if checks.check(b.returncode == 0, f"statistics restart: restarted run ({b.errors()[:1]})"):
        last_a = [v[-1] for v in a.runs()[-1].values()]
        last_b = [v[-1] for v in b.runs()[-1].values()]
        print("after 400 samples, uninterrupted:", last_a[1:], "\n                      restarted:", last_b[1:])
        rel = max(abs(x - y) / max(abs(x), 1e-300) for x, y in zip(last_a[1:], last_b[1:]))
        checks.check(last_a[5] == last_b[5] == 400 and rel < 1e-12,
                     f"running means, std devs and correlations continue across write_restart/read_restart "
                     f"(max relative difference {rel:.1e})")

# ---- energy balance, Eq. 6 vs Eq. 7 and the servo over a window
WIN = [("work", h.wall("work")), ("ekin", "v_ekin"), ("elastic", f"c_diss[{D('last_elastic')}]"),
       ("samples", f"c_diss[{D('samples')}]")]
WIN_END = WIN + [(c, f"c_diss[{D(c)}]") for c in
                 ("diss", "gs_act_sum", "gs_sum", "mu7_of_means", "mu6_of_means", "Z", "phi", "I",
                  "sliding_fraction", "stick_power", "gamma_t")] + [("sig_lmp", "f_avg"), ("P", h.wall("pressure"))]
window = f"""
compute fyt top reduce sum fy
variable sig_lmp equal c_fyt/(lx*lz)
variable ratio equal {h.wall("sigma_top")}/v_sig_lmp
variable nwin equal ceil({WINDOW}*{pv['gap']}/(2*{pv['Vw']}*{pv['dt']}))
fix avg all ave/time 1 $(v_nwin) $(v_nwin+step) v_sig_lmp
thermo_style custom step {" ".join(k for _, k in WIN)}
thermo_modify format float %.17g
thermo 1
run 1
thermo_style custom step v_ratio
thermo 50
run $(v_nwin-1)
thermo_style custom step {" ".join(k for _, k in WIN_END)}
thermo_modify format float %.17g
thermo 0
run 0
"""
r = cont(2, window)
if checks.check(r.returncode == 0, f"window run ({r.errors()[:1]})"):
    tabs = r.runs()
    t0 = r.runs(["step"] + [n for n, _ in WIN])[0]
    end = {c: v[-1] for c, v in r.runs(["step"] + [n for n, _ in WIN_END])[2].items()}
    start = {c: v[0] for c, v in t0.items()}
    start["elastic"] = t0["elastic"][1]  # the compute's first sample (one step in)
    dt = pv["dt"]
    work = end["work"] - start["work"]
    diss = end["diss"] * end["samples"] * dt
    stick = end["stick_power"] * end["samples"] * dt
    d_kin = end["ekin"] - start["ekin"]
    d_el = end["elastic"] - start["elastic"]
    bal = (diss + stick + d_kin + d_el) / work - 1
    print(f"window {WINDOW} strain, {end['samples']:.0f} samples; wall work {work:.6e} J = dissipation {diss:.6e} J + "
          f"sticking-spring work {stick:+.3e} J + dKE {d_kin:+.3e} J + dU_n {d_el:+.3e} J; balance error {bal:+.4e}")
    checks.check(abs(bal) < 0.01, f"energy balance closes within 1 % ({bal:+.2e})")
    print(f"mu Eq.7 {end['mu7_of_means']:.4f}, Eq.6 {end['mu6_of_means']:.4f}; Z {end['Z']:.3f} phi {end['phi']:.4f} "
          f"I {end['I']:.4f} sliding fraction {end['sliding_fraction']:.3f}")
    checks.check(abs(end["mu6_of_means"] / end["mu7_of_means"] - 1) < 0.02,
                 f"Eq. 6 within 2 % of Eq. 7 ({end['mu6_of_means'] / end['mu7_of_means'] - 1:+.3e})")
    checks.check(end["gs_sum"] >= end["gs_act_sum"] > 0, "|F_t||v_t| >= -F_t.v_t > 0")
    held = end["sig_lmp"] / end["P"] - 1
    print(f"servo: LAMMPS' own mean top-wall stress over the window / P - 1 = {held:+.4f}")
    checks.check(abs(held) < 0.01, f"the servo holds P within 1 % ({held:+.2e})")
    ratios = tabs[1]["v_ratio"]
    checks.check(all(abs(x - 1) < 1e-9 for x in ratios),
                 f"fix column [1] = LAMMPS' wall force sum / area at every thermo line ({len(ratios)} lines)")
checks.done()
