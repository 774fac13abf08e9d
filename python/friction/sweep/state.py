"""Carry a sweep's progress between machines (sessions, a cluster and a laptop)
in the repository: save() copies what the sweep needs to resume from its work
directory (runs/<dataset>-<preset>/) to a state directory
(results/sweep-state/<dataset>-<preset>/), restore() copies it back into an
empty or missing work directory without overwriting anything.

Saved: pack.json, restitution.json (and restitution_dtfracF.json, gamma* at
a preset's other time steps), pack.restart (the shared packing), every
point's seg_KK.json (any number of them), point.json and start.json (a warm
start's source), and its last
segment's restart file where the work directory has it (what the next segment
starts from: an unfinished point resumes from it, a finished one is continued
from it by `sweep run --min-tP` or `--recheck`). Not saved: logs and the
snapshot of inputs and executables (the sweep makes a new one from the
current build). A resumed point continues compute dissipation's statistics
from its restart file, so it needs the same version of the compute (a
different one stops with an ERROR that says so; delete that point's directory
to run it again from the packing).
"""
import os
import re
import shutil

from .errors import SweepError


def wanted(work):
    """Relative paths under `work` that resume needs."""
    out = [f for f in ("pack.json", "restitution.json", "pack.restart") if os.path.exists(os.path.join(work, f))]
    # gamma* at the other time steps of a preset (quick: restitution_dtfrac0.075.json)
    out += sorted(f for f in os.listdir(work) if re.fullmatch(r"restitution_dtfrac[0-9.e+-]+\.json", f))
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
        if "start.json" in files:  # where a warm-started point began (--warm-start)
            out.append(os.path.join(d, "start.json"))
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


def _apart(work, state):
    """SweepError when one directory is the other or inside it: a save would
    copy the work directory into itself and then delete what it had not
    copied (its logs, its snapshot)."""
    w, s = os.path.realpath(work), os.path.realpath(state)
    if w == s or s.startswith(w + os.sep) or w.startswith(s + os.sep):
        raise SweepError(f"--state {state} and --work {work} overlap (one is the other or inside it): the state "
                         "mirrors the work directory and removes what it does not hold; choose a state directory "
                         "outside the work directory")


def save(work, state):
    """Mirrors what `work` resumes from into `state` -> (files copied, [files
    removed from the state: no longer in the work directory])."""
    _apart(work, state)
    if not os.path.isdir(work):
        raise SweepError(f"no work directory {work}")
    if not os.path.exists(os.path.join(work, "pack.json")):
        raise SweepError(f"{work} has no pack.json: not a sweep's work directory; nothing saved")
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
    return n, gone


def restore(state, work):
    """Copies the saved state into `work`, never over a file already there -> files copied."""
    _apart(work, state)
    if not os.path.isdir(state):
        raise SweepError(f"no saved state {state}")
    return copy(state, work, wanted(state), only_missing=True)
