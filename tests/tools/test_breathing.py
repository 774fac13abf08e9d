"""studies/hurley2015/breathing.py with the fake LIGGGHTS (fake_sweep.py): a
finished point of the `tiny` sweep is continued with another piston dashpot
into its own directory, numbered on from the point's segments, the sweep's
work directory untouched (also one restored from a saved state, without a
snapshot: nothing is made in it), the restart script given `zeta`, each new
segment marked as breathing.py's; a second call resumes; misuse (a bad zeta
or segment count, an unfinished point, no work directory, a restart script
without fix walls) is one line naming the option, no traceback."""
import os
import shutil
import tempfile

from friction import sweep

import commands
from checklist import Checklist
from fake_sweep import FIX, LAUNCHER, Env, tree

check = Checklist("test_breathing")


def clean_error(p, *words):
    rc, out, err = p
    return commands.one_line_error(rc, out, err, "breathing.py", *words)


with tempfile.TemporaryDirectory() as tmp:
    e = Env(tmp)
    work = e.work("work")
    rc, out = e.sweep("run", work, "--points", "0")
    check(rc == 0 and os.path.exists(os.path.join(work, "point_00", "point.json")),
          f"the fake sweep finishes point 0 (exit {rc})")
    own = len(sweep.read_segments(os.path.join(work, "point_00")))
    before = tree(work)
    out = os.path.join(tmp, "z10")

    def breathing(*args, point="0", zeta="10", segments="2", work_dir=work, out_dir=out):
        return commands.run(commands.study("breathing", "tiny", "--preset", "tiny", "--point", point, "--zeta", zeta,
                                           "--segments", segments, "--work", work_dir, "--out", out_dir,
                                           "--launcher", LAUNCHER, *args), env=e.env)

    rc, stdout, err = breathing()
    names = [f"seg_{own:02d}.json", f"seg_{own + 1:02d}.json"]
    check(rc == 0 and all(os.path.exists(os.path.join(out, f)) for f in names),
          f"two new segments, numbered on from the point's {own} ({sorted(os.listdir(out))}; exit {rc} "
          f"{err.strip()[-300:]})")
    check(f"| zeta 10: segment {own} |" in stdout and f"| zeta 10: segment {own + 1} |" in stdout
          and "| zeta 1: window mean" in stdout and "| zeta 10: mean ± se (2 blocks) |" in stdout,
          "the table: the point's window, then each new segment")
    check(tree(work) == before, "the sweep's work directory is untouched (no file added, changed or removed)")
    check(all("breathing.py" in str(sweep.read_json(os.path.join(out, f)).get("written_by", "")) for f in names),
          "each new segment says it is breathing.py's (written_by), so the sweep would refuse it")
    patched = open(os.path.join(out, "inputs", "shear_restart.lmp")).read()
    snap = open(os.path.join(work, "snapshot", "inputs", "shear_restart.lmp")).read()
    check(FIX.strip() + " zeta 10.0\n" in patched and snap.count("zeta") == 0,
          "the copy's fix walls gets zeta; the sweep's snapshot does not")
    rc, stdout, err = breathing(segments="3")
    check(rc == 0 and stdout.count("done (") == 1 and os.path.exists(os.path.join(out, f"seg_{own + 2:02d}.json")),
          "a second call keeps the two segments and runs one more")

    # a work directory restored from a saved state has no snapshot: breathing makes none there
    restored = os.path.join(tmp, "restored")
    shutil.copytree(work, restored, ignore=shutil.ignore_patterns("snapshot", "pack.lock", "log.*"))
    before = tree(restored)
    rc, stdout, err = breathing(work_dir=restored, out_dir=os.path.join(tmp, "z10-restored"), segments="1")
    check(rc == 0 and tree(restored) == before and not os.path.exists(os.path.join(restored, "snapshot")),
          f"a work directory without a snapshot (restored from a state) is only read: no snapshot, lock or "
          f"cache made in it (exit {rc}, {sorted(set(tree(restored)) - set(before))[:3]})")

    for what, args, words in [
        ("negative zeta", dict(zeta="-1"), ("--zeta", "must be >= 0")),
        ("no segment", dict(segments="0"), ("--segments", "must be >= 1")),
        ("an unfinished point", dict(point="2"), ("--point 2", "not a finished point")),
        ("no work directory", dict(work_dir=os.path.join(tmp, "nosuch")), ("--work", "no such sweep work directory")),
    ]:
        p = breathing(**args)
        check(clean_error(p, *words), f"{what}: a one-line error ({(p[1] + p[2]).strip()[-200:]})")
    with open(os.path.join(work, "snapshot", "inputs", "shear_restart.lmp"), "w") as f:
        f.write("read_restart ${restart_file}\n")
    p = breathing()
    check(clean_error(p, "no `fix walls all pressure/wall` line"),
          f"a restart script without fix walls: refused ({(p[1] + p[2]).strip()[-200:]})")

check.finish()
