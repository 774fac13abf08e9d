#!/usr/bin/python3
"""A stand-in for `mpirun -np N liggghts-friction` in the sweep driver's fast
tests (tests/tools/test_sweep_input.py): used as `--launcher "python3
fake_liggghts.py"`, it gets the executable and LIGGGHTS' arguments, and for
inputs/sweep_pack.lmp and inputs/sweep_segment.lmp writes the log lines
the sweep parses (constant values, cumulative sample counts) and a small
restart file in LIGGGHTS 3.8's layout (header, then one chunk of 10 atom
records). $FAKE_LIGGGHTS_CTRL (a JSON file) can make a run misbehave:
{"rules": [{"script": "segment", "point": 1, "seg": 1, "mode": M, "times": 1}]}
with M = error (exit 1 with an ERROR line), truncate (exit 0, restart cut at
60 %), silent (exit 0, nothing printed), norestart (exit 0, no restart),
wrongdt (a segment that prints 1.5 x the dt it was given).
$FAKE_LIGGGHTS_SEGREGATION=s: the segments print that size segregation
(mean and end; default 0). inputs/sweep_warm.lmp (a warm start's rewrite)
prints nothing and writes its restart file."""
import json
import os
import struct
import sys

from friction import columns, sweep
from friction.sweep.config import time_step

NATOMS, RECORD = 10, 20


def restart_bytes():
    header = b"fake LIGGGHTS restart header" + struct.pack("<7i", 1, 2, 3, -1, 7, 300, -1)
    chunk = []
    for i in range(NATOMS):
        chunk += [float(RECORD)] + [0.001 * i + j for j in range(RECORD - 1)]
    return header + struct.pack("<i", len(chunk)) + struct.pack(f"<{len(chunk)}d", *chunk)


def rule(script, point, seg):
    path = os.environ.get("FAKE_LIGGGHTS_CTRL")
    if not path or not os.path.exists(path):
        return None
    with open(path) as f:
        ctrl = json.load(f)
    for r in ctrl.get("rules", []):
        if r.get("script") == script and r.get("point", point) == point and r.get("seg", seg) == seg \
                and r.get("times", 1) > 0:
            r["times"] = r.get("times", 1) - 1
            with open(path, "w") as f:
                json.dump(ctrl, f)
            return r["mode"]
    return None


def main():
    args = sys.argv[2:]  # argv[1] is the executable
    script = os.path.basename(args[args.index("-in") + 1])
    log = args[args.index("-log") + 1]
    var = {args[i + 1]: args[i + 2] for i in range(len(args)) if args[i] == "-var"}
    out = var["restart_out"]
    if script == "sweep_pack.lmp":
        kind, point, seg = "pack", None, None
        lines = ["sweep pack: gap 0.01 lx 0.005 lz 0.005 dt 3e-06 walls_bottom 2 walls_top 2 flowing 6"]
    elif script == "sweep_warm.lmp":
        kind, point, seg = "warm", None, None
        lines = []
    else:
        here = os.path.basename(os.getcwd())  # a sweep's point_KK (breathing.py: any directory)
        kind, point, seg = "segment", int(here[6:]) if here.startswith("point_") else None, int(out[4:6])
        nseg = int(var["nseg"])
        dt = time_step(float(var["stiff"]), float(var["dtfrac"]))  # what shear_params.lmp would set
        diss = {m: 1.0 for m in sweep.COMPUTE_MEANS}
        diss.update({m + "_std": 0.01 for m in sweep.COMPUTE_MEANS})
        diss.update({m: 0.001 for m in columns.DISS_EXTRAS})  # every column the real script prints
        diss.update(samples=50.0 * (seg + 1), mu7_of_means=1.0, mu6_of_means=1.0, detached_fraction=0.0)
        # FAKE_LIGGGHTS_MU7_AMP=a: mu7's segment means alternate 1 + a, 1 - a, ... (the compute prints
        # running means over the equal segments: their mean so far), so its window has a standard error
        amp = float(os.environ.get("FAKE_LIGGGHTS_MU7_AMP", "0"))
        diss["mu7"] = sum(1.0 + amp * (-1) ** k for k in range(seg + 1)) / (seg + 1)
        lines = [f"sweep walls: sigma_top 1000 sigma_bottom 1000 shear 400 gap 0.01 gammadot_wall 10 power 1 "
                 f"vx 0.05 shear_top 400 shear_bottom 400 power_shear 1 power_piston 0 vy2 0 gap2 1e-4 "
                 f"steps {nseg} dt {dt!r}",
                 "sweep diss: " + " ".join(f"{k} {v!r}" for k, v in diss.items())]
        segregation = float(os.environ.get("FAKE_LIGGGHTS_SEGREGATION", "0"))
        lines.append(f"sweep structure: segregation {segregation!r} segregation_end {segregation!r}")
    mode = rule(kind, point, seg)
    if mode == "wrongdt":  # an engine that ignored the sweep's dtfrac (a stale input)
        lines[0] = lines[0].replace(f"dt {dt!r}", f"dt {1.5 * dt!r}")
    if mode == "error":
        print("ERROR: fake LIGGGHTS: told to fail")
        sys.exit(1)
    if mode == "silent":
        lines = []
    with open(log, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    if mode != "norestart":
        data = restart_bytes()
        with open(out, "wb") as f:
            f.write(data[:int(0.6 * len(data))] if mode == "truncate" else data)


if __name__ == "__main__":
    main()
