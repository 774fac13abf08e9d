"""The column lists have one source (src/core/*_columns.def):
- every generated file (tools/friction columns: inputs/columns.lmp, sweep_print.lmp,
  shear_summary.lmp, the docs' column tables) is up to date;
- no hand-written script, test, benchmark, doc page or README names a
  compute dissipation or fix pressure/wall column by its full-layout position
  (c_diss[12], f_walls[5]): they use ${col_...}, harness.diss() or keyword
  values, so a moved column cannot shift them silently;
- the docs list every column of each style exactly once, in order (compute
  dissipation/atom and /local: docs/compute-dissipation-atom.md), and the
  per-atom columns' global sums name keys of the vector.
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
# A literal index c_ID[N] of a compute dissipation or f_ID[N] of a fix
# pressure/wall names a column by its position in the full layout: refused
# (use ${col_KEY}, harness.diss(), or keyword values, whose indices are the
# script's own). ID is such a style's where the file (or, in a markdown page,
# the code block) defines it so, and diss / walls, the names the project's
# scripts use, everywhere; a definition with `values` allows literal indices.
LITERAL = re.compile(r"\b([cf])_(\w+)\[(\d+)\]")
DEFINED = re.compile(r"\b(compute|fix)\s+(\w+)\s+\S+\s+(dissipation|pressure/wall)(?=\s|$)(.*)", re.M)


def literal_hits(text):
    """Line numbers of literal full-layout indices in `text` (one file or code block)."""
    styles = {("c", "diss"): False, ("f", "walls"): False}  # kind, ID -> defined with values
    for m in DEFINED.finditer(text):
        kind = "c" if m.group(1) == "compute" else "f"
        styles[(kind, m.group(2))] = styles.get((kind, m.group(2)), False) or " values " in m.group(4) + " "
    out = []
    for k, line in enumerate(text.splitlines(), 1):
        for m in LITERAL.finditer(line):
            key = (m.group(1), m.group(2))
            if key in styles and not styles[key]:
                out.append(k)
    return out


def blocks(path):
    """(first line, text) of each part checked on its own: the file, or each code block of a markdown page."""
    text = open(path, errors="replace").read()
    if not path.endswith(".md"):
        return [(1, text)]
    parts, start, inside = [], 0, False
    lines = text.splitlines()
    for k, line in enumerate(lines):
        if line.strip().startswith("```"):
            if inside:
                parts.append((start + 1, "\n".join(lines[start:k])))
            inside, start = not inside, k + 1
    return parts  # (prose may show the form it warns against)


hits = []
for top in ("inputs", "tests", "benchmarks", "tools", "python", "studies", "docs", "README.md"):
    paths = [os.path.join(ROOT, top)] if top.endswith(".md") else \
        [os.path.join(d, f) for d, _, fs in os.walk(os.path.join(ROOT, top)) for f in fs]
    for p in paths:
        f = os.path.basename(p)
        if p in GENERATED or not (f.endswith((".py", ".lmp", ".md", ".sh")) or f.startswith("in.")) \
                or f == "test_columns.py" or "/notes/" in p:
            continue
        for first, text in blocks(p):
            hits += [f"{os.path.relpath(p, ROOT)}:{first + k - 1}" for k in literal_hits(text)]
check(not hits, "no literal c_diss[N] or f_walls[N] (full-layout positions) outside generated files" +
      (": " + ", ".join(hits) if hits else ""))

# the Python side's order (columns.diss_vector_keys, WALL_KEYS, PROFILE_KEYS) starts with the frozen layout 1
# (tests/core/layout1_keys.txt; test_output_layout checks the C++ side against the same file)
sections, name = {}, None
for line in open(os.path.join(ROOT, "tests", "core", "layout1_keys.txt")):
    line = line.strip()
    if line.startswith("["):
        name = line
        sections[name] = []
    elif line and not line.startswith("#"):
        sections[name].append(line)
for name, keys in (("[compute dissipation vector]", columns.diss_vector_keys()),
                   ("[compute dissipation profile]", columns.PROFILE_KEYS),
                   ("[fix pressure/wall vector]", columns.WALL_KEYS),
                   ("[compute dissipation/atom columns]", columns.RATE_KEYS)):
    frozen = sections.get(name, [])
    check(frozen and keys[:len(frozen)] == frozen, f"python/friction/columns.py's {name[1:-1]} starts with layout 1 "
                                                   f"({len(frozen)} keys)")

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
# compute dissipation/atom and /local: the page lists every column once, in order, and each
# column's global keys are keys of compute dissipation's vector
path = os.path.join(ROOT, "docs", "compute-dissipation-atom.md")
text = open(path).read() if os.path.exists(path) else ""
for marker, keys in (("dissipation-atom", columns.RATE_KEYS), ("dissipation-local", ["i", "j"] + columns.RATE_KEYS)):
    m = re.search(rf"<!-- columns:{marker} -->\n(.*?)<!-- /columns:{marker} -->", text, flags=re.S)
    listed = re.findall(r"^\| (\d+) \| `(\w+)` \|", m.group(1), flags=re.M) if m else []
    check([k for _, k in listed] == keys and [int(n) for n, _ in listed] == list(range(1, len(keys) + 1)),
          f"docs/compute-dissipation-atom.md lists the {marker} columns in order ({len(keys)})")
vector = set(columns.diss_vector_keys())
unknown = [k for c in columns.RATE for _, k in c.global_keys if k not in vector]
check(not unknown, "contact_rate_columns.def's global sums name keys of the vector" +
      (": unknown " + ", ".join(unknown) if unknown else ""))
print(f"test_columns: {'FAIL' if failed else 'ok'}")
sys.exit(1 if failed else 0)
