#!/usr/bin/python3
"""MPI scaling of the shear scene with this package's styles, measured side by
side in one invocation: the same restart file continued for the same steps on
each rank count (interleaved rounds, medians), plus the identity of the physics
(the first sample's sums of compute dissipation on every rank count).

    benchmarks/scaling.py [--grains N] [--steps S] [--rounds R] [--ranks 1,2]

Runs unchanged at more ranks on a larger machine (--ranks 1,2,4,8).
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "liggghts"))
import harness  # noqa: E402

RUN = harness.CONTINUE_HEAD + """compute diss flow dissipation wall walls every {every} start $(step+1)
thermo_style custom step {cols}
thermo_modify format float %.17g
thermo {steps}
run {steps}
"""
SUMS = ["sigma_yy", "sigma_yx", "diss", "diss_paper", "nc", "gn_sum", "gs_sum", "gs_act_sum", "stick_power"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grains", type=int, default=10000)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--hd", type=float, default=20)
    a = ap.parse_args()
    ranks = [int(r) for r in a.ranks.split(",")]
    cell = dict(N=a.grains, hd=a.hd, nthermo=100000, strain=0.5, I=0.1)
    prep, pv, base = harness.prepare(cell, np=max(ranks), timeout=7200)
    if prep.returncode != 0:
        sys.exit("prepare failed: " + str(prep.errors()))
    vw = pv["Vw"]
    cols = " ".join(f"c_diss[{harness.diss(c)}]" for c in SUMS)

    # identical physics: one sampled step from the same state
    first = {}
    for np in ranks:
        res = harness.run(RUN.format(restart=base, vw=repr(vw), every=1, cols=cols, steps=1), np=np,
                          variables=cell, timeout=3600)
        if res.returncode != 0:
            sys.exit(f"{np} ranks failed: {res.errors()[:2]}")
        t = res.runs(["step"] + SUMS)[-1]
        first[np] = [t[c][-1] for c in SUMS]
    worst = max(abs(x - y) / max(abs(x), 1e-300) for np in ranks for x, y in zip(first[ranks[0]], first[np]))
    print(f"first-sample sums on {ranks} ranks agree to {worst:.2e} relative")

    times = {np: [] for np in ranks}
    for r in range(a.rounds):
        for np in ranks:
            res = harness.run(RUN.format(restart=base, vw=repr(vw), every=100, cols=cols, steps=a.steps), np=np,
                              variables=cell, timeout=3600)
            if res.returncode != 0:
                sys.exit(f"{np} ranks failed: {res.errors()[:2]}")
            times[np].append(harness.loop_time(res))
        print(f"round {r + 1}/{a.rounds}: " + ", ".join(f"{np} ranks {t[-1]:.2f} s" for np, t in times.items()),
              flush=True)
    print(f"\n{a.grains} grains, {a.steps} steps (fix pressure/wall + compute dissipation every 100), "
          f"{a.rounds} rounds:")
    print(f"{'ranks':>5} {'time [s]':>9} {'speed-up':>9} {'grain-steps/s':>14}")
    for np, ts in times.items():
        speedup = statistics.median(s / t for s, t in zip(times[ranks[0]], ts))
        print(f"{np:>5} {statistics.median(ts):>9.3f} {speedup:>9.3f} {a.grains * a.steps / statistics.median(ts):>14.3e}")


if __name__ == "__main__":
    main()
