"""A sweep with a fake LIGGGHTS (fake_liggghts.py as --launcher) for the
tools' fast tests: a temporary directory with stand-in executables, empty
input scripts, and work directories of the `tiny` data set and preset."""
import json
import os
import subprocess

from friction import sweep
from friction.sweep import config as cfg

import commands

HERE = os.path.dirname(os.path.abspath(__file__))
FAKE = os.path.join(HERE, "fake_liggghts.py")
LAUNCHER = f"{commands.PY} {FAKE}"
FIX = "fix walls all pressure/wall bottom bot top top pressure ${P} vx ${vwall}\n"


class Env:
    def __init__(self, tmp):
        self.tmp = tmp
        bindir = os.path.join(tmp, "bin")
        os.makedirs(bindir)
        for name in ("liggghts-friction", "friction-restitution"):
            with open(os.path.join(bindir, name), "w") as f:
                f.write("#!/bin/sh\necho never run >&2\nexit 1\n")
            os.chmod(os.path.join(bindir, name), 0o755)
        self.inputs = os.path.join(tmp, "inputs")
        os.makedirs(self.inputs)
        for name in ("sweep_pack.lmp", "sweep_segment.lmp"):
            open(os.path.join(self.inputs, name), "w").close()
        with open(os.path.join(self.inputs, "shear_restart.lmp"), "w") as f:
            f.write("read_restart ${restart_file}\n" + FIX + "timestep ${dt}\n")
        self.env = commands.environment(FRICTION_EXE=os.path.join(bindir, "liggghts-friction"),
                                        FRICTION_RESTITUTION=os.path.join(bindir, "friction-restitution"),
                                        FRICTION_INPUTS=self.inputs)

    def work(self, name, cache=True, e_ref=0.5):
        """A fresh work directory with the restitution cache of tiny/tiny (no friction-restitution run)."""
        work = os.path.join(self.tmp, name)
        os.makedirs(work)
        if cache:
            n = cfg.scene_numbers("tiny")
            sweep.write_json(os.path.join(work, "restitution.json"),
                             dict(gstar=1.0, gamman=1e8, e_ref=e_ref, v_ref=n["vref"], kn=n["kn"], dt=n["dt"]))
        return work

    def sweep(self, command, work, *extra, rules=None, csv_path=None, launcher=None, env=None, timeout=300):
        """`tools/friction sweep COMMAND tiny --preset tiny` on work -> (exit status, stdout and stderr)."""
        ctrl = os.path.join(self.tmp, os.path.basename(work) + ".ctrl.json")
        with open(ctrl, "w") as f:
            json.dump(dict(rules=rules or []), f)
        args = commands.friction("sweep", command, "tiny", "--preset", "tiny", "--work", work,
                                 "--csv", csv_path or work + ".csv", "--launcher", launcher or LAUNCHER, *extra)
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                           env=dict(env or self.env, FAKE_LIGGGHTS_CTRL=ctrl), timeout=timeout)
        return p.returncode, p.stdout


def tree(path):
    """relative name -> contents (bytes) of every file under path."""
    out = {}
    for d, _, files in os.walk(path):
        for f in files:
            p = os.path.join(d, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, path)] = fh.read()
    return out
