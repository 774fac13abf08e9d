"""tools/paper_table.py: the verdict of a number against the paper's (within
2 of our standard errors plus the precision the paper states it with), and a
table without rows (a sweep not started) gives a table, not a traceback."""
import csv
import math
import os
import subprocess
import sys
import tempfile

TOOLS = os.environ.get("FRICTION_TOOLS", os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
sys.path.insert(0, TOOLS)
import paper_table as pt  # noqa: E402

failures, checked = [], []


def check(ok, what):
    checked.append(what)
    print("PASS" if ok else "FAIL", what)
    if not ok:
        failures.append(what)


# 0.585 +- 0.001 against ~0.59 (precision 0.01): |d| 0.005 <= 2 * 0.001 + 0.01
check(pt.verdict(0.585, 0.001, 0.59, 0.01) == "agrees", "within 2 sigma plus the paper's precision: agrees")
# 0.56 +- 0.001: |d| 0.03 > 0.012, 30 sigma
v = pt.verdict(0.56, 0.001, 0.59, 0.01)
check(v.startswith("differs by -0.03") and "(30 sigma)" in v, f"outside: differs, with the distance in sigma ({v})")
# the errors count: 0.56 +- 0.015 agrees (0.03 <= 0.04)
check(pt.verdict(0.56, 0.015, 0.59, 0.01) == "agrees", "a larger error widens the band")
check(pt.verdict(float("nan"), 0.1, 0.59, 0.01) == "-" and pt.verdict(None, 0.1, 0.59, 0.01) == "-",
      "no value (a failed fit): '-'")
v = pt.verdict(0.585, 0.001, 0.59, 0.01, lowest_I=0.04)
check(v.startswith("agrees") and "range incomplete (lowest I 0.04)" in v,
      f"quasi-static values from points above I = {pt.QUASI_STATIC_I}: flagged ({v})")
check("range incomplete" not in pt.verdict(0.585, 0.001, 0.59, 0.01, lowest_I=0.001),
      "from points down to I = 0.001: not flagged")
check(pt.verdict(0.5, 0.0, 0.4, 0.05) == "differs by +0.1", "no error (a derived limit): the distance only")

# a table with the header only
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "empty.csv")
    with open(path, "w", newline="") as f:
        csv.writer(f).writerow(["dataset", "preset", "point", "I_target", "status", "steady", "I", "phi"])
    r = subprocess.run([sys.executable, os.path.join(TOOLS, "paper_table.py"), "--ds1", path, "--ds2", path],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    check(r.returncode == 0 and "| quantity | paper | ours | verdict |" in r.stdout,
          f"tables without rows: a table (exit {r.returncode}: {r.stdout.strip().splitlines()[-1][:100]})")
print(f"test_paper_table: {len(checked) - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
