#!/usr/bin/python3
"""The LAMMPS styles' cost against stock LAMMPS, measured side by side in one
invocation (the machine is noisy: configurations interleaved and repeated,
ratios are medians of per-round ratios). All continue one restart file of the
sheared packing of inputs/lammps/in.shear for the same number of steps:

  lmp        Debian's stock `lmp`, walls moved by stock `fix move linear` (no servo)
  driver     the same script on lammps-friction (the driver itself)
  wall       fix pressure/wall
  diss100    + compute dissipation every 100 steps (the default)
  diss1      + compute dissipation every step

and the 1 to 2 rank speed-up of `lmp` and of diss100 (--ranks).

    benchmarks/lammps_overhead.py [--grains N] [--steps S] [--rounds R] [--hd H] [--ranks 1,2] [--quick-pack]

Prints each configuration's median loop time (LAMMPS' "Loop time"), its ratio
to `lmp`, the compute's own time share, the cost of one sample in contact
passes (diss1: compute time per sample over LAMMPS' Pair time per step of the
same run), and the speed-ups.
"""
import functools
import os
import shutil
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "lammps"))
import lmp_harness as h  # noqa: E402
import bench_rounds  # noqa: E402

WALL = h.CONTINUE_HEAD
# Stock dynamics: the same restart, walls translated by fix move at +-V
STOCK = h.CONTINUE_HEAD.replace("include ${{inputs}}/lammps/shear_restart.lmp\n", "") + """
processors      * 1 *
newton          off
read_restart    ${{restart_file}}
comm_modify     vel yes
neighbor        $(0.2*v_d) bin
neigh_modify    delay 0
include ${{inputs}}/lammps/contact_law.lmp
""" + bench_rounds.STOCK_WALLS
TAIL = bench_rounds.TAIL


def pair_time(res):
    """LAMMPS' Pair time (average over ranks) of the last run [s]."""
    for line in reversed(res.output.splitlines()):
        if line.startswith("Pair "):
            return float(line.split("|")[2])
    raise RuntimeError("no pair time:\n" + res.output[-2000:])


def main():
    ap = bench_rounds.arguments()
    ap.add_argument("--ranks", default="1,2", help="rank counts; the first is the one of the overhead table")
    ap.add_argument("--lmp", default=shutil.which("lmp") or "/usr/bin/lmp", help="stock LAMMPS")
    ap.add_argument("--quick-pack", action="store_true", help="a short packing (the smoke test)")
    a = ap.parse_args()
    ranks = [int(r) for r in a.ranks.split(",")]
    cell = dict(N=a.grains, hd=a.hd, nthermo=100000, strain=0.5, I=0.1)
    if a.quick_pack:
        cell.update(np_pack=5000, np_dense=5000, tcomp=10, trelax=2, strain=0.2)
    prep, pv, base = h.prepare(cell, np=max(ranks), timeout=3600)
    if prep.returncode != 0:
        sys.exit("prepare failed: " + str(prep.errors()))
    fmt = dict(restart=base, vw=repr(pv["Vw"]), mvw=repr(-pv["Vw"]), steps=a.steps)
    stock = STOCK.format(**fmt) + TAIL.format(extra="", **fmt)
    diss = {every: WALL.format(**fmt) + f"compute diss flow dissipation wall walls every {every}\n" +
            TAIL.format(extra=f"c_diss[{h.diss('time_share')}]", **fmt) for every in (100, 1)}
    np0 = ranks[0]
    # (name, script, program, ranks)
    configs = [("lmp", stock, a.lmp, np0), ("driver", stock, h.LAMMPS, np0),
               ("wall", WALL.format(**fmt) + TAIL.format(extra="f_walls[${col_wall_sigma_top}]", **fmt), h.LAMMPS, np0),
               ("diss100", diss[100], h.LAMMPS, np0), ("diss1", diss[1], h.LAMMPS, np0)]
    for np in ranks[1:]:
        configs += [(f"lmp@{np}", stock, a.lmp, np), (f"diss100@{np}", diss[100], h.LAMMPS, np)]
    times, share, per_sample = bench_rounds.timed_rounds(
        a.rounds, [(name, script, dict(exe=exe, np=np)) for name, script, exe, np in configs],
        functools.partial(h.run, variables=cell, timeout=3600), a.steps, pair_time)

    def ratio(x, y):
        return statistics.median(p / q for p, q in zip(times[x], times[y]))

    print(f"\nLAMMPS: {a.grains} grains, {a.steps} steps, {np0} rank(s), {a.rounds} rounds; median of per-round ratios:")
    print(f"{'config':<10} {'time [s]':>9} {'ratio to lmp':>13} {'compute share':>14}")
    for name in ("lmp", "driver", "wall", "diss100", "diss1"):
        s = f"{share[name]:.4f}" if name in share else ""
        print(f"{name:<10} {statistics.median(times[name]):>9.3f} {ratio(name, 'lmp'):>13.4f} {s:>14}")
    print(f"one sample of compute dissipation (every step: its own time / samples) costs "
          f"{statistics.median(per_sample):.3f} contact passes (LAMMPS' Pair time / steps of the same run)")
    for np in ranks[1:]:
        print(f"speed-up {np0} -> {np} ranks: lmp {ratio('lmp', f'lmp@{np}'):.3f}, "
              f"lammps-friction with compute dissipation every 100 {ratio('diss100', f'diss100@{np}'):.3f}")


if __name__ == "__main__":
    main()
