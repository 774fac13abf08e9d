"""tools/doc_blocks.py: a generated block that no longer matches its command's
output is found (file and line named) and rewritten, text outside the blocks
is kept byte for byte, malformed blocks and commands other than
tools/friction's are refused with an ERROR; and the repository's own docs
are current (their tables are those of the committed results, made by the
package's commands and the studies' scripts)."""
import os
import shutil
import subprocess
import sys
import tempfile

import commands
from checklist import Checklist

SCRIPT = os.path.join(commands.ROOT, "tools", "doc_blocks.py")

check = Checklist("test_doc_blocks")


def doc_blocks(*args, root=None):
    extra = ["--root", root] if root else []
    return subprocess.run([sys.executable, SCRIPT, *args, *extra], capture_output=True, text=True, errors="replace",
                          env=commands.environment())


with tempfile.TemporaryDirectory() as tmp:
    os.makedirs(os.path.join(tmp, "tools"))
    os.makedirs(os.path.join(tmp, "docs"))
    os.makedirs(os.path.join(tmp, "studies", "x"))
    shutil.copy2(os.path.join(commands.ROOT, "tools", "friction"), os.path.join(tmp, "tools", "friction"))
    with open(os.path.join(tmp, "studies", "x", "table.py"), "w") as f:
        f.write("import sys\nprint('| n |')\nprint('|---|')\nfor a in sys.argv[1:]:\n    print(f'| {a} |')\n")
    with open(os.path.join(tmp, "studies", "x", "fails.py"), "w") as f:
        f.write("import sys\nsys.exit('no such table')\n")
    with open(os.path.join(tmp, "README.md"), "w") as f:
        f.write("# x\n")
    page = os.path.join(tmp, "docs", "page.md")
    before = "Intro  with  spaces\n\n"
    after = "\nTail text.\n"
    with open(page, "w") as f:
        f.write(before + "<!-- BEGIN generated: tools/friction studies/x/table.py 1 2 -->\n| n |\n|---|\n| 1 |\n"
                "<!-- END generated -->" + after)
    r = doc_blocks("check", root=tmp)
    stale = "docs/page.md:3: stale block of `tools/friction studies/x/table.py 1 2`"
    check(r.returncode == 1 and stale in r.stderr,
          f"a stale block: check exits 1 naming file and line ({r.stderr.strip()})")
    r = doc_blocks("update", root=tmp)
    text = open(page).read()
    check(r.returncode == 0 and "| 1 |\n| 2 |\n<!-- END generated -->" in text, "update writes the command's output")
    check(text.startswith(before) and text.endswith("<!-- END generated -->" + after),
          "text outside the block is kept byte for byte")
    r = doc_blocks("check", root=tmp)
    check(r.returncode == 0 and not r.stderr, f"after update: check passes ({r.stderr.strip()})")
    r = doc_blocks("update", root=tmp)
    check(r.returncode == 0 and not r.stdout and open(page).read() == text, "a current block is not rewritten")
    os.makedirs(os.path.join(tmp, "benchmarks"))
    with open(os.path.join(tmp, "benchmarks", "RESULTS.md"), "w") as f:
        f.write("<!-- BEGIN generated: tools/friction studies/x/table.py 3 -->\n<!-- END generated -->\n")
    r = doc_blocks("check", root=tmp)
    check(r.returncode == 1 and "benchmarks/RESULTS.md:1: stale block" in r.stderr,
          f"benchmarks/RESULTS.md is scanned too ({r.stderr.strip()})")
    doc_blocks("update", root=tmp)

    cases = [
        ("<!-- BEGIN generated: tools/friction studies/x/table.py 1 -->\n| n |\n",
         "docs/page.md:1: BEGIN generated without"),
        ("x\n<!-- END generated -->\n", "docs/page.md:2: END without a BEGIN"),
        ("<!-- BEGIN generated: tools/friction studies/x/table.py -->\n"
         "<!-- BEGIN generated: tools/friction studies/x/table.py -->\n<!-- END generated -->\n",
         "docs/page.md:2: BEGIN inside the block opened at line 1"),
        ("<!-- BEGIN generated: rm -rf docs -->\n<!-- END generated -->\n", "only tools/friction COMMAND"),
        ("<!-- BEGIN generated: tools/friction -->\n<!-- END generated -->\n", "only tools/friction COMMAND"),
        ("<!-- BEGIN generated: tools/doc_blocks.py update -->\n<!-- END generated -->\n",
         "only tools/friction COMMAND"),
        ("<!-- BEGIN generated: tools/friction studies/../../x.py -->\n<!-- END generated -->\n",
         "no such script studies/../../x.py"),
        ("<!-- BEGIN generated: tools/friction studies/x/missing.py -->\n<!-- END generated -->\n",
         "no such script studies/x/missing.py"),
        ("<!-- BEGIN generated: tools/friction studies/x/fails.py -->\n<!-- END generated -->\n",
         "failed (exit 1): no such table"),
    ]
    for body, message in cases:
        with open(page, "w") as f:
            f.write(body)
        r = doc_blocks("update", root=tmp)
        check(r.returncode == 2 and "ERROR:" in r.stderr and message in r.stderr and open(page).read() == body,
              f"refused, file untouched: {message} ({r.stderr.strip()[:120]})")

r = doc_blocks("check")
check(r.returncode == 0, "the repository's docs are current with the committed results" +
      (f": {r.stderr.strip()}" if r.returncode else ""))
check.finish()
