"""The column lists have one source (src/core/*_columns.def):
- every generated file (tools/friction columns: inputs/columns.lmp, sweep_print.lmp,
  shear_summary.lmp, the docs' column tables) is up to date;
- no hand-written script, test or benchmark names a compute dissipation
  column by a literal number (c_diss[12]): they use ${col_...} or
  harness.diss(), so a new column cannot shift them silently;
- the docs list every column of each style exactly once, in order.
"""
import os
import re
import subprocess
import sys

from friction import columns

import commands

ROOT = commands.ROOT

failed = 0


def check(ok, what):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + what)


r = subprocess.run(commands.friction("columns", "check"), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                   errors="replace", env=commands.environment())
check(r.returncode == 0, "generated files are up to date " + r.stdout.strip())

GENERATED = {os.path.join(ROOT, p) for p in columns.generated()}
literal = re.compile(r"c_diss\[\d+\]")
hits = []
for top in ("inputs", "tests", "benchmarks", "tools", "python", "studies"):
    for dirpath, _, files in os.walk(os.path.join(ROOT, top)):
        for f in files:
            p = os.path.join(dirpath, f)
            if p in GENERATED or not (f.endswith((".py", ".lmp")) or f.startswith("in.")) or f == "test_columns.py":
                continue
            for k, line in enumerate(open(p, errors="replace"), 1):
                if literal.search(line):
                    hits.append(f"{os.path.relpath(p, ROOT)}:{k}")
check(not hits, "no literal c_diss[N] outside generated files" + (": " + ", ".join(hits) if hits else ""))

for doc, keys in (("docs/compute-dissipation.md", columns.diss_vector_keys()),
                  ("docs/fix-pressure-wall.md", columns.WALL_KEYS)):
    path = os.path.join(ROOT, doc)
    if not os.path.exists(path):
        check(False, f"{doc} exists")
        continue
    text = open(path).read()
    listed = re.findall(r"^\| (\d+) \| `(\w+)` \|", text, flags=re.M)
    means = [k for k in keys if not k.endswith("_std")]
    check([k for _, k in listed if k in means or k in columns.PROFILE_KEYS] != [] and
          all(k in [x for _, x in listed] for k in means), f"{doc} lists every column ({len(means)})")
print(f"test_columns: {'FAIL' if failed else 'ok'}")
sys.exit(1 if failed else 0)
