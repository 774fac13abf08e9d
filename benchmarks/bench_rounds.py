"""What the overhead benchmarks (overhead.py on LIGGGHTS, lammps_overhead.py on
LAMMPS) share: the end of their stock-walls script and the run tail of every
configuration, and the timing rounds (configurations interleaved and
repeated, the machine being noisy)."""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "liggghts"))
import harness  # noqa: E402

# The end of the stock script (after the contact law): the flowing grains
# integrated, the wall grains translated by fix move at +-V [m/s] (no servo).
# Format with vw=<wall speed>, mvw=<minus it>.
STOCK_WALLS = """timestep        ${{dt}}
fix integ flow nve/sphere
fix mtop top move linear {vw} 0 0
fix mbot bot move linear {mvw} 0 0
"""
# The run of every configuration; format with steps=<steps>, extra=<more thermo keywords>.
TAIL = """
thermo_style custom step ke {extra}
thermo {steps}
run {steps}
"""


def arguments():
    """The command line both benchmarks take (each adds its own options): the
    cell's grains and flowing-layer height, the steps of each run, the rounds."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--grains", type=int, default=3000)
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--hd", type=float, default=20, help="flowing-layer height / d (in.shear's hd)")
    return ap


def timed_rounds(rounds, configs, run, steps, pair_time, after=None):
    """The timing rounds: each round runs every configuration of `configs`,
    (name, script, keyword arguments), once, in order, as run(script, **kwargs)
    (a harness.Result; exits if a run fails), then prints the round's loop
    times. after(name, result), if given, sees each run.

    Returns (times, share, per_sample): times {name: each round's "Loop time"
    [s]}; share {name: the compute's time share, the last thermo column of
    the configurations named diss*, last round}; per_sample [per round: the
    cost of one sample of diss1 (a run of `steps` steps sampling every step)
    in contact passes, its compute time per sample over pair_time(result),
    the run's Pair time, per step]."""
    times = {name: [] for name, _, _ in configs}
    share, per_sample = {}, []
    for r in range(rounds):
        for name, script, kwargs in configs:
            res = run(script, **kwargs)
            if res.returncode != 0:
                sys.exit(f"{name} failed: {res.errors()[:2]} {res.output[-1500:]}")
            times[name].append(harness.loop_time(res))
            if name.startswith("diss"):
                share[name] = res.runs()[-1][list(res.runs()[-1])[-1]][-1]
            if name == "diss1":  # one sample against one contact pass, in the same run
                per_sample.append(share[name] * times[name][-1] / steps / (pair_time(res) / steps))
            if after:
                after(name, res)
        print(f"round {r + 1}/{rounds}: " + ", ".join(f"{k} {v[-1]:.2f} s" for k, v in times.items()), flush=True)
    return times, share, per_sample
