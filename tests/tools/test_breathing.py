"""tools/breathing.py with the fake LIGGGHTS (fake_liggghts.py): a finished
point of the `tiny` sweep is continued with another piston dashpot into its
own directory, numbered on from the point's segments, the point's directory
untouched, the restart script given `zeta`; a second call resumes; misuse
(a bad zeta or segment count, an unfinished point, no work directory, a
restart script without fix walls) is one line naming the option, no traceback."""
import hashlib
import os
import subprocess
import sys
import tempfile

TOOLS = os.environ.get("FRICTION_TOOLS", os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, TOOLS)
import sweep  # noqa: E402
import sweep_config as cfg  # noqa: E402

sys.path.insert(0, HERE)
from checklist import Checklist  # noqa: E402

check = Checklist("test_breathing")
PY = sys.executable
LAUNCHER = f"{PY} {os.path.join(HERE, 'fake_liggghts.py')}"
FIX = "fix walls all pressure/wall bottom bot top top pressure ${P} vx ${vwall}\n"


def tree(path):
    """name -> sha1 of every file under path."""
    out = {}
    for d, _, files in os.walk(path):
        for f in files:
            p = os.path.join(d, f)
            out[os.path.relpath(p, path)] = hashlib.sha1(open(p, "rb").read()).hexdigest()
    return out


def clean_error(p, *words):
    text = p.stdout + p.stderr
    return p.returncode != 0 and "Traceback" not in text and all(w in text for w in words)


with tempfile.TemporaryDirectory() as tmp:
    bindir, inputs = os.path.join(tmp, "bin"), os.path.join(tmp, "inputs")
    os.makedirs(bindir)
    os.makedirs(inputs)
    for name in ("liggghts-friction", "friction-restitution"):
        with open(os.path.join(bindir, name), "w") as f:
            f.write("#!/bin/sh\necho never run >&2\nexit 1\n")
        os.chmod(os.path.join(bindir, name), 0o755)
    for name in ("sweep_pack.lmp", "sweep_segment.lmp"):
        open(os.path.join(inputs, name), "w").close()
    with open(os.path.join(inputs, "shear_restart.lmp"), "w") as f:
        f.write("read_restart ${restart_file}\n" + FIX + "timestep ${dt}\n")
    env = dict(os.environ, FRICTION_EXE=os.path.join(bindir, "liggghts-friction"),
               FRICTION_RESTITUTION=os.path.join(bindir, "friction-restitution"),
               FRICTION_INPUTS=inputs, FRICTION_TOOLS=TOOLS, PYTHONDONTWRITEBYTECODE="1")
    work = os.path.join(tmp, "work")
    os.makedirs(work)
    n = cfg.scene_numbers("tiny")
    sweep.write_json(os.path.join(work, "restitution.json"),
                     dict(gstar=1.0, gamman=1e8, e_ref=0.5, v_ref=n["vref"], kn=n["kn"], dt=n["dt"]))
    p = subprocess.run([PY, os.path.join(TOOLS, "sweep.py"), "run", "tiny", "--preset", "tiny", "--work", work,
                        "--csv", work + ".csv", "--points", "0", "--launcher", LAUNCHER],
                       capture_output=True, text=True, errors="replace", env=env, timeout=300)
    check(p.returncode == 0 and os.path.exists(os.path.join(work, "point_00", "point.json")),
          f"the fake sweep finishes point 0 (exit {p.returncode})")
    own = len(sweep.read_segments(os.path.join(work, "point_00")))
    before = tree(os.path.join(work, "point_00"))
    out = os.path.join(tmp, "z10")

    def breathing(*args, point="0", zeta="10", segments="2", work_dir=work):
        return subprocess.run([PY, os.path.join(TOOLS, "breathing.py"), "tiny", "--preset", "tiny", "--point", point,
                               "--zeta", zeta, "--segments", segments, "--work", work_dir, "--out", out,
                               "--launcher", LAUNCHER, *args],
                              capture_output=True, text=True, errors="replace", env=env, timeout=300)

    p = breathing()
    names = [f"seg_{own:02d}.json", f"seg_{own + 1:02d}.json"]
    check(p.returncode == 0 and all(os.path.exists(os.path.join(out, f)) for f in names),
          f"two new segments, numbered on from the point's {own} ({sorted(os.listdir(out))}; exit {p.returncode} "
          f"{p.stderr.strip()[-300:]})")
    check(f"| zeta 10: segment {own} |" in p.stdout and f"| zeta 10: segment {own + 1} |" in p.stdout
          and "| zeta 1: window mean" in p.stdout and "| zeta 10: mean ± se (2 blocks) |" in p.stdout, "the table: the point's window, then each new segment")
    check(tree(os.path.join(work, "point_00")) == before, "the point's own directory is untouched")
    patched = open(os.path.join(out, "inputs", "shear_restart.lmp")).read()
    snap = open(os.path.join(work, "snapshot", "inputs", "shear_restart.lmp")).read()
    check(FIX.strip() + " zeta 10.0\n" in patched and snap.count("zeta") == 0,
          "the copy's fix walls gets zeta; the sweep's snapshot does not")
    p = breathing(segments="3")
    check(p.returncode == 0 and p.stdout.count("done (") == 1 and os.path.exists(os.path.join(out, f"seg_{own + 2:02d}.json")),
          "a second call keeps the two segments and runs one more")

    for what, args, words in [
        ("negative zeta", dict(zeta="-1"), ("--zeta", "must be >= 0")),
        ("no segment", dict(segments="0"), ("--segments", "must be >= 1")),
        ("an unfinished point", dict(point="2"), ("--point 2", "not a finished point")),
        ("no work directory", dict(work_dir=os.path.join(tmp, "nosuch")), ("--work", "no such sweep work directory")),
    ]:
        p = breathing(**args)
        check(clean_error(p, "breathing.py", *words), f"{what}: a one-line error ({(p.stdout + p.stderr).strip()[-200:]})")
    with open(os.path.join(work, "snapshot", "inputs", "shear_restart.lmp"), "w") as f:
        f.write("read_restart ${restart_file}\n")
    p = breathing()
    check(clean_error(p, "breathing.py", "no `fix walls all pressure/wall` line"),
          f"a restart script without fix walls: refused ({(p.stdout + p.stderr).strip()[-200:]})")

check.finish()
