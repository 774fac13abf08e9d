"""The check that the LIGGGHTS shear test (test_dissipation_shear.py) and the
LAMMPS one (tests/lammps/test_lammps_shear.py) share: rank invariance of one
sample of compute dissipation in the sheared cell. The LAMMPS test imports
this module after lmp_harness, which puts tests/liggghts/ on the path."""
import harness

D = harness.diss  # column numbers of compute dissipation by name
# The sums of one sample compared across rank counts (nc 5th, sliding_fraction 9th)
SUMS = [D(c) for c in ("sigma_yy", "sigma_yx", "diss", "diss_paper", "nc", "gn_sum", "gs_sum", "gs_act_sum",
                        "sliding_fraction", "layer_h", "elastic")]
ONE_STEP = ("thermo_style custom step " + " ".join(f"c_diss[{k}]" for k in SUMS) +
            "\nthermo_modify format float %.17g\nthermo 1\nrun 1\n")


def rank_invariance(checks, cont, sliding=False):
    """From one restart file, the first sample's sums (SUMS) on 1, 2 and 4 MPI
    ranks agree to 1e-10 relative (each contact counted once), and contacts
    are counted (with `sliding`: and some slide). cont(np, body) runs the
    test's continuation script with `body` on np ranks."""
    vals = {}
    for np in (1, 2, 4):
        r = cont(np, ONE_STEP)
        if checks.check(r.returncode == 0, f"{np} ranks: one sampled step ({r.errors()[:1]})"):
            t = r.runs()[-1]
            vals[np] = [t[c][-1] for c in list(t)[1:]]
    if len(vals) == 3:
        worst = max(abs(a - b) / max(abs(a), 1e-300) for np in (2, 4) for a, b in zip(vals[1], vals[np]))
        for np in (1, 2, 4):
            print(f"{np}-rank sums:", ["%.10e" % v for v in vals[np]])
        checks.check(worst < 1e-10, f"1, 2, 4 ranks: same sums to {worst:.2e} < 1e-10 relative")
        if sliding:
            checks.check(vals[1][4] > 0 and vals[1][8] > 0, f"contacts counted: {vals[1][4]:.0f}, some sliding")
        else:
            checks.check(vals[1][4] > 0, f"contacts counted: {vals[1][4]:.0f}")  # nc
