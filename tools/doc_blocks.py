#!/usr/bin/python3
"""Generated blocks in the docs: tables that come from the committed results,
so that a page never quotes a number its table no longer holds.

  /usr/bin/python3 tools/doc_blocks.py update   # rewrite every block from its command
  /usr/bin/python3 tools/doc_blocks.py check    # exit 1 naming each stale block (CTest)

A block is written in a markdown file as

  <!-- BEGIN generated: tools/friction studies/hurley2015/friction_measures.py results/ds1-fast.csv -->
  ... the command's standard output ...
  <!-- END generated -->

The command is the repository's tools/friction with its arguments (paths
relative to the repository): a command of the package (`tools/friction
sweep presets`) or a script of the studies (`tools/friction
studies/NAME/SCRIPT.py ...`), run from the repository root with this Python
(FRICTION_PYTHON); nothing else is run. Files scanned: README.md, docs/*.md,
docs/notes/*.md and benchmarks/RESULTS.md (or the files given with --files).
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = re.compile(r"^<!-- BEGIN generated: (.+?) -->$")
END = "<!-- END generated -->"


class BlockError(Exception):
    pass


def blocks(text, name):
    """[(command, first body line, end line)] of a file's lines; a BEGIN
    without END, an END without BEGIN or a nested BEGIN is a BlockError."""
    out, open_at = [], None
    lines = text.split("\n")
    for n, line in enumerate(lines):
        m = BEGIN.match(line.strip())
        if m:
            if open_at is not None:
                raise BlockError(f"{name}:{n + 1}: BEGIN inside the block opened at line {open_at[1]}")
            open_at = (m.group(1), n + 1)
        elif line.strip() == END:
            if open_at is None:
                raise BlockError(f"{name}:{n + 1}: END without a BEGIN")
            out.append((open_at[0], open_at[1], n))
            open_at = None
    if open_at is not None:
        raise BlockError(f"{name}:{open_at[1]}: BEGIN generated without {END}")
    return out


ALLOWED = "only tools/friction COMMAND ... or tools/friction studies/NAME/SCRIPT.py ... are run"


def run(command, root=ROOT):
    """The standard output of one block's command (tools/friction ...)."""
    argv = shlex.split(command)
    wrapper = os.path.join(root, "tools", "friction")
    if len(argv) < 2 or argv[0] != "tools/friction" or not os.path.isfile(wrapper):
        raise BlockError(f"command '{command}': {ALLOWED}")
    if argv[1].endswith(".py") and not (re.fullmatch(r"studies/[A-Za-z0-9_-]+/[A-Za-z0-9_]+\.py", argv[1])
                                        and os.path.isfile(os.path.join(root, argv[1]))):
        raise BlockError(f"command '{command}': {ALLOWED} (no such script {argv[1]})")
    p = subprocess.run(["sh", wrapper] + argv[1:], cwd=root, capture_output=True, text=True, errors="replace",
                       env=dict(os.environ, FRICTION_PYTHON=sys.executable))
    if p.returncode != 0:
        raise BlockError(f"command '{command}' failed (exit {p.returncode}): {p.stderr.strip()[-500:]}")
    return p.stdout


def process(path, write, root=ROOT):
    """Stale blocks of one file [(command, line)]; with write, rewritten."""
    name = os.path.relpath(path, root)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    stale, pieces, last = [], [], 0
    for command, body, end in blocks(text, name):
        fresh = run(command, root).rstrip("\n").split("\n")
        if lines[body:end] != fresh:
            stale.append((command, body))
        pieces += lines[last:body] + fresh
        last = end
    pieces += lines[last:]
    if write and stale:
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(pieces))
    return stale


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=["update", "check"])
    ap.add_argument("--files", nargs="+", default=None, help="markdown files (default README.md, docs/*.md, docs/notes/*.md, benchmarks/RESULTS.md)")
    ap.add_argument("--root", default=ROOT, help=argparse.SUPPRESS)  # the tests' fixture repository
    a = ap.parse_args(argv)
    files = a.files or ([os.path.join(a.root, "README.md")] + sorted(glob.glob(os.path.join(a.root, "docs", "*.md")))
                        + sorted(glob.glob(os.path.join(a.root, "docs", "notes", "*.md")))
                        + [p for p in [os.path.join(a.root, "benchmarks", "RESULTS.md")] if os.path.exists(p)])
    bad = 0
    try:
        for path in files:
            for command, line in process(path, a.action == "update", a.root):
                bad += 1
                rel = os.path.relpath(path, a.root)
                if a.action == "check":
                    print(f"doc_blocks.py: {rel}:{line}: stale block of `{command}`: run "
                          "/usr/bin/python3 tools/doc_blocks.py update", file=sys.stderr)
                else:
                    print(f"doc_blocks.py: {rel}:{line}: rewrote the block of `{command}`")
    except BlockError as e:
        print(f"doc_blocks.py: ERROR: {e}", file=sys.stderr)
        return 2
    return 1 if bad and a.action == "check" else 0


if __name__ == "__main__":
    sys.exit(main())
