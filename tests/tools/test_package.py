"""The package and its command line as documented:
- a user's run gets the plain environment: engine.environment() and a
  Sweep's add Open MPI's run-as-root and oversubscription only under the
  tests (FRICTION_TEST=1);
- no module of python/friction changes sys.path;
- every script path the repository's files name (tools/X.py,
  studies/NAME/X.py, benchmarks/X.py) exists, and every `tools/friction
  COMMAND` and `tools/friction sweep WHAT` they write is a command of the CLI;
- every command answers --help."""
import ast
import os
import re
import subprocess
import tempfile

import commands
from checklist import Checklist

check = Checklist("test_package")
ROOT = commands.ROOT
MPI = ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "OMPI_MCA_rmaps_base_oversubscribe")
PROBE = """import os, tempfile
from friction import engine
from friction.sweep import Sweep
env = engine.environment()
sw = Sweep("tiny", "tiny", 1, tempfile.mkdtemp(dir=os.environ["PROBE_DIR"]), quiet=True)
print(sorted(k for k in env if k.startswith("OMPI_")), sorted(k for k in sw.env if k.startswith("OMPI_")))
"""

with tempfile.TemporaryDirectory() as tmp:
    base = {k: v for k, v in commands.environment(PROBE_DIR=tmp).items() if not k.startswith("OMPI_")}
    base.pop("FRICTION_TEST", None)
    for test, want in ((None, "[] []"), ("1", str([sorted(MPI)] * 2)[1:-1].replace("], [", "] ["))):
        env = dict(base, **({"FRICTION_TEST": test} if test else {}))
        rc, out, err = commands.run([commands.PY, "-c", PROBE], env=env)
        check(rc == 0 and out.strip() == want, f"FRICTION_TEST={test or 'unset'}: the engine's and a sweep's "
                                               f"Open MPI settings are {out.strip() or err.strip()[-200:]}")

patched = []
for d, _, files in os.walk(os.path.join(ROOT, "python", "friction")):
    for f in files:
        if f.endswith(".py"):
            path = os.path.join(d, f)
            tree = ast.parse(open(path).read(), path)
            patched += [f"{os.path.relpath(path, ROOT)}:{n.lineno}" for n in ast.walk(tree)
                        if isinstance(n, ast.Attribute) and n.attr == "path" and isinstance(n.value, ast.Name)
                        and n.value.id == "sys"]
check(not patched, f"no module of the package touches sys.path ({patched})")

TEXT = (".md", ".py", ".sh", ".txt", ".lmp", ".def", ".h", ".cpp", ".csv")
SKIP = {"build", "runs", ".git", "__pycache__", "sweep-state"}
FIXTURES = {"tests/tools/test_doc_blocks.py", "tests/tools/test_package.py"}  # fixture paths, this test's patterns
stale, bad_commands = [], []
# the commands, from the package's own parser (one list)
from friction import cli as _cli  # noqa: E402
cli = set(next(a for a in _cli.parser()._actions if a.__class__.__name__ == "_SubParsersAction").choices)
check({"sweep", "table", "state", "figures", "columns", "profiles", "tutorials", "rolling"} <= cli,
      f"the parser's commands ({sorted(cli)})")
_sub = next(a for a in _cli.parser()._actions if a.__class__.__name__ == "_SubParsersAction")
sweep_what = set(next(a for a in _sub.choices["sweep"]._actions
                      if a.__class__.__name__ == "_SubParsersAction").choices)  # the parser's too
check({"run", "slurm", "table", "presets", "datasets", "cost"} <= sweep_what, f"sweep's commands ({sorted(sweep_what)})")
for d, dirs, files in os.walk(ROOT):
    dirs[:] = [x for x in dirs if x not in SKIP and not x.startswith("build")]
    for f in files:
        if not (f.endswith(TEXT) or f in ("CMakeLists.txt", "run", "friction")):
            continue
        path = os.path.join(d, f)
        rel = os.path.relpath(path, ROOT)
        if rel in FIXTURES:
            continue
        text = open(path, errors="replace").read()
        for m in re.finditer(r"(?<![\w/.])((?:tools|benchmarks|studies/[\w-]+)/[a-z_]+\.py)", text):
            if not os.path.exists(os.path.join(ROOT, m.group(1))):
                stale.append(f"{rel}: {m.group(1)}")
        if not f.endswith((".md", ".sh")):  # commands as the docs and scripts write them
            continue
        for m in re.finditer(r"tools/friction (\S+)(?: (\w+))?", text):
            word, what = m.group(1).strip("`'\".,;:)"), m.group(2)
            if word.startswith(("studies/", "benchmarks/", "SCRIPT", "COMMAND", "ARGS", "...", "$", "--help")):
                continue
            in_code = text[text.rfind("\n", 0, m.start()) + 1:m.start()].strip() in ("", "$")  # a command line
            if word not in cli or (word == "sweep" and in_code and what not in sweep_what):
                bad_commands.append(f"{rel}: tools/friction {word} {what or ''}".rstrip())
check(not stale, f"every script path the repository names exists ({len(stale)} stale: {stale[:6]})")
check(not bad_commands, f"every `tools/friction COMMAND` written is one ({bad_commands[:6]})")

for argv in (["--help"], ["sweep", "--help"], ["sweep", "run", "--help"], ["sweep", "slurm", "--help"],
             ["table", "--help"], ["state", "--help"], ["figures", "--help"], ["columns", "--help"],
             ["profiles", "run", "--help"], ["profiles", "plot", "--help"], ["tutorials", "--help"]):
    rc, out, err = commands.run(commands.friction(*argv))
    check(rc == 0 and "usage:" in out, f"tools/friction {' '.join(argv)}: exit {rc}")
p = subprocess.run(["sh", os.path.join(ROOT, "tools", "friction"), "sweep", "datasets"], capture_output=True,
                   text=True, errors="replace", env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
check(p.returncode == 0 and "| `ds1` | 26 |" in p.stdout, "tools/friction finds the package without PYTHONPATH")
check.finish()
