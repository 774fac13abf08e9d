"""studies/hurley2015/rejudge.py on the committed state of DS1 at `fast`
(results/sweep-state/ds1-fast): at each point's own segment count, today's
rule (rule.judge) gives the table's row (no "state differs": the truth is the
committed table, written by the sweep when the points ran); the first
segment count at which the rule finishes a point is at most the table's
(points 21, 22 ran to 150 segments under --min-tP 300: fewer), and the row
there is printed with its difference in standard errors. On the DS1
`quick` state, --keep-warm-seg0 (what if a warm start's segment 0 at the
coarse time step stays in the window) moves only those points. A table
that is not a sweep table stops it with one line naming the file."""
import os
import re

import commands
from checklist import Checklist

check = Checklist("test_rejudge")
STATE = os.path.join(commands.ROOT, "results", "sweep-state", "ds1-fast")
TABLE = os.path.join(commands.ROOT, "results", "ds1-fast.csv")
rc, out, err = commands.run(commands.study("rejudge", STATE, "--table", TABLE, "--points", "5,21,22"))
rows = {int(m.group(1)): m for m in re.finditer(r"^\| (\d+) \| \S+ \| (\d+), \S+ \+- \S+( \(state differs[^|]*)? \| "
                                                r"(\d+) \|", out, re.M)}
check(rc == 0 and sorted(rows) == [5, 21, 22], f"runs, three rows ({err.strip()[-200:]})")
check(all(m.group(3) is None for m in rows.values()), "at the table's own segment counts the rule gives its rows")
check(all(int(m.group(4)) <= int(m.group(2)) for m in rows.values()),
      f"finished after at most the table's segments ({[(k, m.group(4), m.group(2)) for k, m in rows.items()]})")
check(all(int(rows[k].group(4)) < int(rows[k].group(2)) for k in (21, 22) if k in rows),
      "points 21, 22 (run to 150 by --min-tP) finish earlier by the rule")
# --keep-warm-seg0 on the committed DS1 `quick` state (warm starts, t_c/13.3 at points 0-13): without it
# the rule gives the table's rows; with it, a warm point at the coarse time step may begin its window with
# segment 0 and finish one segment earlier, a warm point at the preset's dt (21) and the cold one (25) not
QSTATE = os.path.join(commands.ROOT, "results", "sweep-state", "ds1-quick")
QTABLE = os.path.join(commands.ROOT, "results", "ds1-quick.csv")
ROW = re.compile(r"^\| (\d+) \| \S+ \| (\d+), \S+ \+- \S+( \(state differs[^|]*)? \| (\d+) \| (\d+) \|", re.M)
rc, out, err = commands.run(commands.study("rejudge", QSTATE, "--table", QTABLE, "--points", "2,3,21,25"))
plain = {int(m.group(1)): m for m in ROW.finditer(out)}
check(rc == 0 and sorted(plain) == [2, 3, 21, 25] and all(m.group(3) is None for m in plain.values()),
      f"quick: at the table's own segment counts the rule gives its rows ({err.strip()[-200:]})")
rc, out, err = commands.run(commands.study("rejudge", QSTATE, "--table", QTABLE, "--points", "2,3,21,25",
                                           "--keep-warm-seg0"))
kept = {int(m.group(1)): m for m in ROW.finditer(out)}
check(rc == 0 and sorted(kept) == [2, 3, 21, 25] and all(kept[k].group(5) == "0" for k in (2, 3))
      and all(int(kept[k].group(4)) < int(kept[k].group(2)) for k in (2, 3)),
      f"--keep-warm-seg0: points 2, 3 (warm, t_c/13.3) window from segment 0, finished earlier "
      f"({[(k, kept[k].group(4), kept[k].group(5)) for k in (2, 3) if k in kept]})")
check(all(k in kept and k in plain and kept[k].group(0) == plain[k].group(0) for k in (21, 25)),
      "--keep-warm-seg0: point 21 (warm at t_c/20) and 25 (from the packing) as without it")
bad = os.path.join(commands.ROOT, "README.md")
rc, out, err = commands.run(commands.study("rejudge", STATE, "--table", bad))
last = err.strip().splitlines()[-1] if err.strip() else ""
check(rc != 0 and "Traceback" not in err and "README.md" in last, f"not a table: {last[:150]}")
check.finish()
