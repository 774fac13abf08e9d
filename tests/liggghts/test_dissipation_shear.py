"""compute dissipation in steady shear of a small cell (fix pressure/wall):

- rank invariance: from one restart file, the first sample's sums on 1, 2 and
  4 MPI ranks agree to 1e-10 relative (each contact counted once);
- energy balance: over a window of steady shear, the work of the walls
  (fix pressure/wall f_ID[8]) equals the integral of the total dissipation
  (flowing-flowing and flowing-wall contacts, -F_t.v_t for sliding) plus the
  change of kinetic and elastic energy, within 1 %;
- Eq. 6 (all dissipation, mean factors) within 2 % of Eq. 7 (mean stresses);
- reports the size of the paper's |F_t||v_t| bias.

    test_dissipation_shear.py I
"""
import os
import sys

import cells
import harness
import rank_checks

I = float(sys.argv[1])
CELL = dict(cells.SHEAR, I=I, strain=2.0)
WINDOW = 4.0 if I < 0.2 else 10.0  # strain of the averaging window (longer at high I: larger fluctuations)


CONTINUE = harness.CONTINUE_HEAD + """compute diss flow dissipation wall walls every 1 start $(step+1) tangential_damping off
compute ke flow ke
compute rke flow erotate/sphere
variable ekin equal c_ke+c_rke
{body}
"""
D = harness.diss  # column numbers of compute dissipation by name
checks = harness.Checks(f"test_dissipation_shear I={I}")
prep, pv, base = harness.prepare(CELL, np=2, timeout=900)
if not checks.check(prep.returncode == 0, f"prepare: exit {prep.returncode} {prep.errors()[:1]}"):
    checks.done()


def cont(np, body):
    return harness.run(CONTINUE.format(restart=base, dt=repr(pv["dt"]), vw=repr(pv["Vw"]), body=body), np=np,
                       variables=dict(CELL), timeout=1200)


# ---- rank invariance of one sample
rank_checks.rank_invariance(checks, cont)

# ---- Eq. 7 against LIGGGHTS' own virial: with the group `all` (no walls, no
# slab) sigma_yy V = sum l_y f_y must equal -sum of compute stress/atom over all
# grains, which LIGGGHTS accumulates in its own force pass of the same step.
virial = CONTINUE.replace("compute diss flow dissipation wall walls", "compute diss all dissipation")
virial = virial.format(restart=base, dt=repr(pv["dt"]), vw=repr(pv["Vw"]), body="""
compute sa all stress/atom pair
compute st all reduce sum c_sa[1] c_sa[2] c_sa[3]
variable lig equal -c_st[2]
variable ours equal c_diss[%d]*vol
thermo_style custom step v_lig v_ours c_diss[%d]""" % (D("sigma_yy"), D("nc")) + """
thermo_modify format float %.17g
thermo 1
run 1
""")
for np in (1, 2):
    r = harness.run(virial, np=np, variables=dict(CELL), timeout=600)
    if checks.check(r.returncode == 0, f"virial check on {np} ranks: run ({r.errors()[:1]})"):
        t = r.runs("step lig ours nc".split())[0]
        # one sampled step: the compute's mean over one sample is that step's value
        rel = abs(t["lig"][1] - t["ours"][1]) / abs(t["lig"][1])
        checks.check(rel < 1e-12 and t["nc"][-1] > 0,
                     f"{np} ranks: sum l_y f_y = LIGGGHTS' stress/atom sum to {rel:.1e} (< 1e-12)")

# ---- the running statistics survive a restart: 200 + 200 sampled steps in one
# run vs. the second 200 from the restart file written in the middle (1 rank)
STAT_COLS = [f"c_diss[{D(c)}]" for c in ("diss", "sigma_yy", "mu7", "Z", "samples", "corr_lhs")] + \
            [f"c_diss[{D('diss', std=True)}]"]
stat_out = "thermo_style custom step " + " ".join(STAT_COLS) + "\nthermo_modify format float %.17g\nthermo 100\n"
a = cont(1, stat_out + "run 200\nwrite_restart mid.restart\nrun 200\n")
if checks.check(a.returncode == 0, f"statistics restart: first run ({a.errors()[:1]})"):
    b_script = CONTINUE.format(restart=os.path.join(a.workdir, "mid.restart"), vw=repr(pv["Vw"]),
                               body=stat_out + "run 200\n")
    b = harness.run(b_script, np=1, variables=dict(CELL), timeout=600)
    if checks.check(b.returncode == 0, f"statistics restart: restarted run ({b.errors()[:1]})"):
        ra, rb = a.runs()[-1], b.runs()[-1]
        last_a = [ra[c][-1] for c in ra]
        last_b = [rb[c][-1] for c in rb]
        print("after 400 samples, uninterrupted:", last_a[1:], "\n                      restarted:", last_b[1:])
        checks.check(last_a == last_b and last_a[5] == 400,
                     "running means, std devs and correlations continue bit-for-bit across write_restart/read_restart")

# ---- energy balance and Eq. 6 vs Eq. 7 over a window
# (label, thermo keyword) of the window run's last line
WIN = [("work", harness.wall("work")), ("ekin", "v_ekin"), ("elastic", f"c_diss[{D('last_elastic')}]"),
       ("samples", f"c_diss[{D('samples')}]")]
WIN_END = WIN + [(c, f"c_diss[{D(c)}]") for c in
                 ("diss", "diss_paper", "gs_act_sum", "gs_sum", "mu7", "mu6", "mu6_paper", "mu7_of_means",
                  "mu6_of_means", "Z", "phi", "I", "gammadot", "gammadot_wall", "sliding_fraction", "corr_lhs",
                  "corr_rhs", "time_share", "stick_power", "sigma_yy", "sigma_yx")]
window = f"""
variable nwin equal ceil({WINDOW}*{pv['gap']}/(2*{pv['Vw']}*{pv['dt']}))
thermo_style custom step {" ".join(k for _, k in WIN)}
thermo_modify format float %.17g
thermo 1
run 1
thermo ${{nwin}}
run $(v_nwin-1)
thermo_style custom step {" ".join(k for _, k in WIN_END)}
run 0
"""
r = cont(2, window)
if checks.check(r.returncode == 0, f"window run ({r.errors()[:1]})"):
    t0 = r.runs(["step"] + [n for n, _ in WIN])[0]
    t1 = r.runs(["step"] + [n for n, _ in WIN_END])[2]
    end = {c: v[-1] for c, v in t1.items()}
    start = {c: v[0] for c, v in t0.items()}
    # the compute's elastic energy at the window start: its first sample (one step in)
    start["elastic"] = t0["elastic"][1]
    dt = pv["dt"]
    work = end["work"] - start["work"]
    diss = end["diss"] * end["samples"] * dt
    d_kin = end["ekin"] - start["ekin"]
    d_el = end["elastic"] - start["elastic"]
    stick = end["stick_power"] * end["samples"] * dt
    # Every term is measured on the same steps, so the balance is an identity
    # of the discrete dynamics up to the integrator's O(dt^2) error: no
    # statistical error enters (wall work and dissipation fluctuate together).
    bal = (diss + stick + d_kin + d_el) / work - 1
    print(f"I={I}: window {WINDOW} strain, {end['samples']:.0f} samples; wall work {work:.6e} J = "
          f"dissipation {diss:.6e} J + sticking-spring work {stick:+.3e} J + dKE {d_kin:+.3e} J + "
          f"dU_n {d_el:+.3e} J; balance error {bal:+.4e}; without the sticking-spring term "
          f"{(diss + d_kin + d_el) / work - 1:+.4e}")
    checks.check(abs(bal) < 0.01, f"I={I}: energy balance closes within 1 % ({bal:+.2e})")
    print(f"I={I}: mu Eq.7 {end['mu7_of_means']:.4f}, Eq.6 {end['mu6_of_means']:.4f} (means of per-sample values: "
          f"{end['mu7']:.4f}, {end['mu6']:.4f}); Z {end['Z']:.3f} phi {end['phi']:.4f} I {end['I']:.4f} gammadot "
          f"{end['gammadot']:.2f} (walls {end['gammadot_wall']:.2f}) sliding fraction {end['sliding_fraction']:.3f}")
    print(f"I={I}: layer stress sigma_yy {end['sigma_yy']:.2f} Pa, shear {end['sigma_yx']:.2f} Pa (means over samples)")
    checks.check(abs(end["mu6_of_means"] / end["mu7_of_means"] - 1) < 0.02,
                 f"I={I}: Eq. 6 within 2 % of Eq. 7 ({end['mu6_of_means'] / end['mu7_of_means'] - 1:+.3e})")
    bias = end["gs_sum"] / end["gs_act_sum"] - 1
    print(f"I={I}: paper's |F_t||v_t| exceeds -F_t.v_t by {bias:.2%} of the sliding term "
          f"(Eq. 6 paper form {end['mu6_paper']:.4f}); Eq. 3 fluctuation correlations {end['corr_lhs']:+.3e} (lhs), "
          f"{end['corr_rhs']:+.3e} (rhs); compute time share {end['time_share']:.3f} at every-step sampling")
    checks.check(bias >= 0, f"I={I}: |F_t||v_t| >= -F_t.v_t")
checks.done()
