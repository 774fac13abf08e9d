#!/usr/bin/python3
"""Overhead of this package's styles on the same shear scene, measured side by
side in one invocation (the machine is noisy: configurations are interleaved
and repeated, ratios are medians of per-round ratios).

Configurations, all continuing from one restart file of a sheared packing and
running the same number of steps:
  stock      walls moved by stock `fix move linear` at the same speed (no servo)
  wall       fix pressure/wall
  diss100    + compute dissipation every 100 steps (the default)
  diss10     + compute dissipation every 10 steps
  diss1      + compute dissipation every step
  ledger1    fix pressure/wall + compute dissipation with the every-step energy
             ledger (keyword ledger) and no sample in the run (every 10^9)
  ledger100  the same sampling every 100 steps (diss100 + the ledger)
  stock_exe  `stock` run by Debian's /usr/bin/liggghts: the stock contact
             models, against liggghts-friction's wrappers with no ledger
             asked (skipped if it is not installed)
  pgl100     the users' alternative: stock walls (fix move) + compute
             pair/gran/local + dump local of per-contact data every 100 steps
             (offline recomputation not included; bytes written reported)

    benchmarks/overhead.py [--grains N] [--steps S] [--rounds R] [--np P] [--hd H]

Prints the time of each configuration (LIGGGHTS' "Loop time") and its ratio
to `stock`, the compute's own reported time share, and the cost of one sample
in contact passes (diss1: compute time per sample over LIGGGHTS' Pair time per
step, both from the same run).
"""
import functools
import os
import statistics
import time
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "liggghts"))
import harness  # noqa: E402
import bench_rounds  # noqa: E402


HEAD = harness.CONTINUE_HEAD.replace("include ${{inputs}}/shear_restart.lmp\n", "")
WALL = harness.CONTINUE_HEAD
# Stock dynamics: the same restart, walls translated by fix move at +-V (no servo).
STOCK = HEAD + """
read_restart    ${{restart_file}}
newton          off
communicate     single vel yes
neighbor        $(0.2*v_d) bin
neigh_modify    delay 0
include ${{inputs}}/contact_law.lmp
""" + bench_rounds.STOCK_WALLS
TAIL = bench_rounds.TAIL
STOCK_EXE = "/usr/bin/liggghts"  # Debian's LIGGGHTS executable


def offline_recompute(path):
    """What a user does with the dump afterwards, at the least: per contact the
    branch vector (minimum image in the periodic x and z), the normal and
    tangential parts of force and relative velocity, sum of F_n v_n and of
    |F_t||v_t| per sample. (Without spin, radii, overlap or the contact
    history in the dump it cannot split the viscous force or tell sliding;
    this is a lower bound of the user's offline cost.) Returns (seconds,
    contact records, per-sample sums)."""
    import numpy as np
    t0 = time.time()
    lines = open(path).read().splitlines()
    sums, records, i, n, box = [], 0, 0, 0, None
    while i < len(lines):
        line = lines[i]
        if line.startswith("ITEM: NUMBER OF ENTRIES"):
            n = int(lines[i + 1])
        elif line.startswith("ITEM: BOX BOUNDS"):
            box = np.array([[float(v) for v in lines[i + 1 + k].split()[:2]] for k in range(3)])
        elif line.startswith("ITEM: ENTRIES"):
            d = np.array(" ".join(lines[i + 1:i + 1 + n]).split(), dtype=float).reshape(n, 18)
            L = box[:, 1] - box[:, 0]
            dx = d[:, 0:3] - d[:, 3:6]
            for k in (0, 2):
                dx[:, k] -= L[k] * np.round(dx[:, k] / L[k])
            en = dx / np.linalg.norm(dx, axis=1)[:, None]
            vr = d[:, 6:9] - d[:, 9:12]
            f = d[:, 15:18]
            vn = np.sum(vr * en, axis=1)
            fn = np.sum(f * en, axis=1)
            ft = f - fn[:, None] * en
            vt = vr - vn[:, None] * en
            sums.append((float(np.sum(fn * vn)), float(np.sum(np.linalg.norm(ft, axis=1) * np.linalg.norm(vt, axis=1)))))
            records += n
            i += n
        i += 1
    return time.time() - t0, records, sums


def pair_time(res):
    """LIGGGHTS' "Pair time" of the last run [s] (its force pass, all steps)."""
    for line in reversed(res.output.splitlines()):
        if line.startswith("Pair  time (%) ="):
            return float(line.split()[4])
    raise RuntimeError("no pair time:\n" + res.output[-2000:])


def main():
    ap = bench_rounds.arguments()
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    cell = dict(N=a.grains, hd=a.hd, nthermo=100000, strain=0.5, I=0.1)
    prep, pv, base = harness.prepare(cell, np=a.np, timeout=3600)
    if prep.returncode != 0:
        sys.exit("prepare failed: " + str(prep.errors()))
    vw = pv["Vw"]
    fmt = dict(restart=base, vw=repr(vw), mvw=repr(-vw), steps=a.steps)
    configs = {
        "stock": STOCK.format(**fmt) + TAIL.format(extra="", **fmt),
        "wall": WALL.format(**fmt) + TAIL.format(extra="f_walls[${col_wall_sigma_top}]", **fmt),
    }
    for every in (100, 10, 1):
        configs[f"diss{every}"] = (WALL.format(**fmt) +
                                   f"compute diss flow dissipation wall walls every {every}\n" +
                                   TAIL.format(extra=f"c_diss[{harness.diss('time_share')}]", **fmt))
    # the every-step ledger (the wrapper models book in the force pass); a
    # thermo column not named diss* (bench_rounds reads those as time shares)
    for name, every in (("ledger1", 10 ** 9), ("ledger100", 100)):
        configs[name] = (WALL.format(**fmt) +
                         f"compute diss flow dissipation wall walls every {every} ledger yes\n" +
                         TAIL.format(extra=f"c_diss[{harness.diss('cum_diss')}]", **fmt))
    configs["pgl100"] = (STOCK.format(**fmt) +
                         "compute pgl all pair/gran/local pos vel id force\n"
                         # pos (6) vel (6) id (3) force (3) = 18 columns per contact
                         "dump dl all local 100 contacts.dump " +
                         " ".join(f"c_pgl[{k}]" for k in range(1, 19)) + "\n" +
                         TAIL.format(extra="", **fmt))
    dump_sizes, offline = [], []
    runs = [(name, script, {}) for name, script in configs.items()]
    if os.path.exists(STOCK_EXE):
        runs.append(("stock_exe", configs["stock"], {"exe": STOCK_EXE}))

    def after(name, res):  # the users' way: the dump's size, its offline recomputation
        if name == "pgl100":
            dump = os.path.join(res.workdir, "contacts.dump")
            dump_sizes.append(os.path.getsize(dump))
            offline.append(offline_recompute(dump))

    times, extra, per_sample = bench_rounds.timed_rounds(
        a.rounds, runs,
        functools.partial(harness.run, np=a.np, variables=cell, timeout=3600), a.steps, pair_time, after)
    dump_bytes = dump_sizes[-1] if dump_sizes else 0
    print(f"\n{a.grains} grains, {a.steps} steps, {a.np} rank(s), {a.rounds} rounds; median of per-round ratios:")
    print(f"{'config':<10} {'time [s]':>9} {'ratio to stock':>15} {'compute share':>14}")
    for name, ts in times.items():
        ratio = statistics.median(t / s for t, s in zip(ts, times["stock"]))
        share = f"{extra[name]:.4f}" if name in extra else ""
        print(f"{name:<10} {statistics.median(ts):>9.3f} {ratio:>15.4f} {share:>14}")
    if "stock_exe" in times:
        r = statistics.median(t / s for t, s in zip(times["stock"], times["stock_exe"]))
        print(f"liggghts-friction's wrapper models without a ledger against Debian's liggghts (stock / stock_exe): {r:.4f}")
    for name, ref in (("ledger1", "wall"), ("ledger100", "diss100")):
        r = statistics.median(t / s for t, s in zip(times[name], times[ref]))
        print(f"the every-step ledger: {name} / {ref} = {r:.4f}")
    print(f"one sample of compute dissipation (every step: its own time / samples) costs "
          f"{statistics.median(per_sample):.3f} contact passes (LIGGGHTS' Pair time / steps of the same run)")
    print(f"pgl100 wrote {dump_bytes / 1e6:.2f} MB of per-contact data for {a.steps // 100} samples")
    t_off = statistics.median(o[0] for o in offline)
    print(f"offline recomputation of that dump (numpy: parse, minimum image, F_n.v_n and |F_t||v_t| without "
          f"spin): {t_off:.3f} s for {offline[0][1]} contact records")
    # costs beyond the dynamics: ours is the compute's own measured time; the
    # users' is the pgl + dump run's excess over stock plus the offline pass
    ours = extra["diss100"] * statistics.median(times["diss100"])
    users = statistics.median(times["pgl100"]) - statistics.median(times["stock"]) + t_off
    print(f"extra cost for {a.steps // 100} samples: compute dissipation {ours:.3f} s (its own time share), "
          f"users' way {users:.3f} s (pgl + dump excess over stock + offline): ratio {users / ours:.1f}")


if __name__ == "__main__":
    main()
