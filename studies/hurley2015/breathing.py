#!/usr/bin/python3
"""Does the servo wall's breathing drive the normal dissipation? Continues a
finished sweep point from its last restart with the piston's dashpot `zeta`
of fix pressure/wall changed (docs/fix-pressure-wall.md; the sweeps use 1),
for a few segments of the point's own length, and prints each new segment's
block (mu_n, Gamma_n/Gamma~, mu7, Z, phi, the piston's rms velocity) next to
the point's own steady-window mean at zeta = 1.

  tools/friction studies/hurley2015/breathing.py ds1 --preset fast --point 4 --zeta 10 --segments 2 \\
      --work runs/ds1-fast --out runs/breathing/z10

The sweep's work directory is only read (nothing is written into it, not
even a lock or a snapshot: the runs use the work directory's own snapshot of
inputs and executables where it has one, else the current build). The new
segments go to --out (their logs, seg_KK.json numbered on from the point's
own, restarts), which must be outside the work directory: a segment there
could be taken for one of the point's own by `tools/friction table
--rebuild`; each new seg_KK.json also says it is breathing.py's
(`written_by`), so the sweep refuses it anywhere. Resumable: segments
already in --out are kept. Blocks are recovered as in the sweep
(friction.stats.decumulate: the compute's statistics continue from the
restart), so the first new block is a block of the new zeta alone. The
piston's rms velocity is in units of sqrt(P/rho).
"""
import argparse
import math
import os
import re
import shutil
import sys

from friction import FrictionError
from friction.files import read_json, write_json
from friction.stats import decumulate
from friction.sweep.runner import Sweep, failure
from friction.sweep.segments import WRITTEN_BY, block_from_log, read_segments

KEYS = ("mu_n", "gn_norm", "mu7_of_means", "Z", "phi", "piston_vy_rms")


def mean_se(blocks):
    """Table cells: each key's mean over the blocks ± its standard error (block scatter / sqrt(n))."""
    cells = []
    for k in KEYS:
        v = [b[k] for b in blocks]
        m = sum(v) / len(v)
        se = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v)) if len(v) > 1 else math.nan
        cells.append(f"{m:.4g} ± {se:.2g}")
    return " | ".join(cells)


def patched_inputs(src, dst, zeta):
    """A copy of the inputs whose restart script gives fix walls `zeta`."""
    if os.path.isdir(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
    path = os.path.join(dst, "shear_restart.lmp")
    text = open(path).read()
    new, n = re.subn(r"^(fix walls all pressure/wall .*)$", rf"\1 zeta {zeta!r}", text, count=1, flags=re.M)
    if n != 1:
        raise FrictionError(f"{os.path.join(src, 'shear_restart.lmp')} has no `fix walls all pressure/wall` line "
                            "to give zeta")
    open(path, "w").write(new)
    return dst


def inside(path, directory):
    """True when path is directory or below it (links resolved)."""
    p, d = os.path.realpath(path), os.path.realpath(directory)
    return p == d or p.startswith(d + os.sep)


def continue_point(a):
    """Runs the new segments into a.out and prints the table; FrictionError for bad input."""
    if a.zeta < 0 or not math.isfinite(a.zeta):
        raise FrictionError(f"--zeta {a.zeta}: must be >= 0")
    if a.segments < 1:
        raise FrictionError(f"--segments {a.segments}: must be >= 1")
    if not os.path.isdir(a.work):
        raise FrictionError(f"--work {a.work}: no such sweep work directory")
    if inside(a.out, a.work):
        raise FrictionError(f"--out {a.out} is inside the sweep's work directory {a.work}: its segments would sit "
                            "among the sweep's files (and, in a point's directory, be averaged into the point by "
                            "`tools/friction table --rebuild`); give a directory outside it")
    sw = Sweep(a.dataset, a.preset, a.np, a.work, launcher=a.launcher, quiet=True, read_only=True)
    pdir = os.path.join(sw.work, f"point_{a.point:02d}")
    done = os.path.join(pdir, "point.json")
    if not os.path.exists(done):
        raise FrictionError(f"{done} is missing: --point {a.point} is not a finished point of {sw.work}")
    row = read_json(done)
    own = read_segments(pdir)[:int(row.get("n_segments", 0) or 0) or None]
    last = os.path.join(pdir, f"seg_{len(own) - 1:02d}.restart")
    if not os.path.exists(last):
        raise FrictionError(f"{last} is missing: the point's last restart is needed")
    a.out = os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    sw.inputs = patched_inputs(sw.inputs, os.path.join(a.out, "inputs"), a.zeta)
    # the new segments are numbered on from the point's own (seg_KK, KK >= its segment count)
    new = []
    while os.path.exists(os.path.join(a.out, f"seg_{len(own) + len(new):02d}.json")):
        new.append(read_json(os.path.join(a.out, f"seg_{len(own) + len(new):02d}.json")))
    while len(new) < a.segments:
        k = len(own) + len(new)
        restart_in = last if not new else os.path.join(a.out, f"seg_{k - 1:02d}.restart")
        rc, text, elapsed = sw.run_engine("sweep_segment.lmp", a.out, dict(
            restart_file=restart_in, vwall=repr(row["vwall"]), nseg=row["steps_per_segment"], every=row["every"],
            restart_out=f"seg_{k:02d}.restart", nthermo=max(1, row["steps_per_segment"] // 5)), f"log.seg_{k:02d}",
            dict(dtfrac=row.get("dtfrac") or sw.pr["dtfrac"]))  # the point's own time step (preset quick)
        if rc != 0:
            raise FrictionError(f"segment {k} failed (log {a.out}/log.seg_{k:02d}): {failure(text, rc)}")
        try:
            seg = block_from_log(text)
        except (KeyError, ValueError, ZeroDivisionError) as e:
            raise FrictionError(f"segment {k}: log {a.out}/log.seg_{k:02d} lacks the sweep's printed values "
                                f"({type(e).__name__} {e})") from None
        seg.update({"wall_time": elapsed, "steps": row["steps_per_segment"],
                    WRITTEN_BY: f"breathing.py (zeta {a.zeta:g}, not the sweep)"})
        write_json(os.path.join(a.out, f"seg_{k:02d}.json"), seg)
        new.append(seg)
        print(f"breathing.py: zeta {a.zeta:g} segment {k} done ({elapsed:.0f} s)", flush=True)
    vref = sw.num["vref"]  # sqrt(P/rho) [m/s]
    blocks = decumulate(own + new)[len(own):]
    start = int(row["window_start"])
    window = decumulate(own)[start:]
    for b in blocks + window:
        b["piston_vy_rms"] /= vref
    print(f"# {a.dataset} {a.preset} point {a.point} (I = {row['I']:.4g}): zeta {a.zeta:g} after its segment "
          f"{len(own) - 1}, against its window (segments {start}..{len(own) - 1}) at zeta 1")
    print("| block | " + " | ".join(KEYS) + " |")
    print("|---|" + "---|" * len(KEYS))
    print(f"| zeta 1: window mean ± se ({len(window)} blocks) | {mean_se(window)} |")
    for n, b in enumerate(blocks):
        print(f"| zeta {a.zeta:g}: segment {len(own) + n} | " + " | ".join(f"{b[k]:.5g}" for k in KEYS) + " |")
    print(f"| zeta {a.zeta:g}: mean ± se ({len(blocks)} blocks) | {mean_se(blocks)} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dataset")
    ap.add_argument("--preset", required=True)
    ap.add_argument("--point", type=int, required=True)
    ap.add_argument("--zeta", type=float, required=True, help="the piston's dashpot, units A sqrt(rho P) (sweeps: 1)")
    ap.add_argument("--segments", type=int, default=2)
    ap.add_argument("--work", required=True, help="the sweep's work directory (only read)")
    ap.add_argument("--out", required=True, help="where the new segments go (outside --work)")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--launcher", default="mpirun -np {np}", help="MPI launcher; {np} is replaced")
    a = ap.parse_args(argv)
    try:
        continue_point(a)
    except FrictionError as e:
        print(f"breathing.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
