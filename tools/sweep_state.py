#!/usr/bin/python3
"""Carry a sweep's progress between machines (sessions, a cluster and a laptop)
in the repository: `save` copies what tools/sweep.py needs to resume from
runs/<dataset>-<preset>/ to results/sweep-state/<dataset>-<preset>/, `restore`
copies it back into an empty or missing work directory.

  /usr/bin/python3 tools/sweep_state.py save ds1 --preset fast
  /usr/bin/python3 tools/sweep_state.py restore ds1 --preset fast
  /usr/bin/python3 tools/sweep.py run ds1 --preset fast --np 1     # continues

Saved: pack.json, restitution.json, pack.restart (the shared packing), every
point's seg_KK.json (any number of them) and point.json, and its last
segment's restart file where the work directory has it (what the next segment
starts from: an unfinished point resumes from it, a finished one is continued
from it by `sweep.py run --min-tP` or `--recheck`). Not saved:
logs and the snapshot of inputs and executables (sweep.py makes a new one from
the current build). A resumed point continues compute dissipation's
statistics from its restart file, so it needs the same version of the compute
(a different one stops with an ERROR that says so; delete that point's
directory to run it again from the packing).
"""
import argparse
import os
import re
import shutil
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def wanted(work):
    """Relative paths under `work` that resume needs."""
    out = [f for f in ("pack.json", "restitution.json", "pack.restart") if os.path.exists(os.path.join(work, f))]
    for d in sorted(os.listdir(work)):
        pdir = os.path.join(work, d)
        if not (d.startswith("point_") and os.path.isdir(pdir)):
            continue
        files = os.listdir(pdir)
        # seg_00.json .. seg_99.json, seg_100.json ..: in the order of their numbers
        segs = sorted((f for f in files if re.fullmatch(r"seg_\d{2,}\.json", f)), key=lambda f: int(f[4:-5]))
        out += [os.path.join(d, f) for f in segs]
        if "point.json" in files:
            out.append(os.path.join(d, "point.json"))
        if segs:  # what the next segment starts from (a finished point: what --min-tP continues)
            last = segs[-1].replace(".json", ".restart")
            if last in files:
                out.append(os.path.join(d, last))
    return out


def copy(src, dst, rels, only_missing):
    n = 0
    for rel in rels:
        a, b = os.path.join(src, rel), os.path.join(dst, rel)
        if only_missing and os.path.exists(b):
            continue
        os.makedirs(os.path.dirname(b), exist_ok=True)
        shutil.copy2(a, b + ".part")
        os.replace(b + ".part", b)
        n += 1
    return n


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["save", "restore"])
    ap.add_argument("dataset")
    ap.add_argument("--preset", default="fast")
    ap.add_argument("--work", default=None, help="work directory (default runs/<dataset>-<preset>)")
    ap.add_argument("--state", default=None, help="state directory (default results/sweep-state/<dataset>-<preset>)")
    a = ap.parse_args(argv)
    name = f"{a.dataset}-{a.preset}"
    work = os.path.abspath(a.work or os.path.join(ROOT, "runs", name))
    state = os.path.abspath(a.state or os.path.join(ROOT, "results", "sweep-state", name))
    if a.command == "save":
        if not os.path.isdir(work):
            sys.exit(f"sweep_state.py: no work directory {work}")
        if not os.path.exists(os.path.join(work, "pack.json")):
            sys.exit(f"sweep_state.py: {work} has no pack.json: not a sweep's work directory; nothing saved")
        rels = wanted(work)
        n = copy(work, state, rels, only_missing=False)
        keep = set(rels)
        # the state mirrors what the work directory would resume from: a
        # point's older restart files are stale once a later segment is saved
        # (or it finished), and a point (or segment) deleted from the work
        # directory, to be computed again, leaves the state too
        gone = []
        for dirpath, _, files in os.walk(state):
            for f in files:
                rel = os.path.relpath(os.path.join(dirpath, f), state)
                if rel not in keep:
                    os.remove(os.path.join(state, rel))
                    if not f.endswith(".restart"):
                        gone.append(rel)
        for d in sorted(os.listdir(state)):
            if d.startswith("point_") and os.path.isdir(os.path.join(state, d)) and not os.listdir(os.path.join(state, d)):
                os.rmdir(os.path.join(state, d))
        print(f"sweep_state.py: saved {n} files of {name} to {os.path.relpath(state, ROOT)}"
              + (f"; removed {len(gone)} no longer in the work directory ({', '.join(gone[:4])}"
                 f"{', ...' if len(gone) > 4 else ''})" if gone else ""))
    else:
        if not os.path.isdir(state):
            sys.exit(f"sweep_state.py: no saved state {state}")
        n = copy(state, work, wanted(state), only_missing=True)
        print(f"sweep_state.py: restored {n} files of {name} to {os.path.relpath(work, ROOT)}")


if __name__ == "__main__":
    main()
