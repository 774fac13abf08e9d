"""Every reader of sweep tables against the same broken tables (friction.tableio
is the one reader): `tools/friction figures` (--ds1, --ds2), the study's
paper_table.py (--ds1, --ds2, --paper-size; the table and --summary),
friction_measures.py (the table, --targets) and compare_presets.py (either
table). Made from the committed results/*.csv:

  error  (exit != 0, no traceback, the last line names the file): a missing
         file, an empty one, a binary one, a header without rows, rows that
         all failed, a missing column I, a non-numeric I, a truncated file, a
         ragged row; for figures and paper_table also a missing
         mu7_of_means; for paper_table also a table that is never steady, a
         `tiny` table as DS1 and DS2's as DS1;
  warn   (a warning naming the file and the point, the row left out): a NaN
         or an inf I; for figures and paper_table a NaN mu7_of_means.

And the numbers: with one of DS2's mu7 NaN, "DS1 ~ DS2 in mu below I" stays
0.155 (a NaN cell moved it to 0.0226 here, to 0.00106 at another point,
before), and tableio's own errors name the line and column."""
import csv
import io
import os
import tempfile

from friction import tableio

import commands
from checklist import Checklist

check = Checklist("test_table_readers")
RESULTS = os.path.join(commands.ROOT, "results")
GOOD = {k: os.path.join(RESULTS, f"{k}.csv") for k in ("ds1-fast", "ds2-fast", "ds1-paper-balances")}


def cells(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def text_of(rows):
    buf = io.StringIO()
    csv.writer(buf).writerows(rows)
    return buf.getvalue()


def broken(good, case):
    """The text (or bytes) of the table `good` broken as `case` says; None: no file at all."""
    rows = cells(good)
    head, body = rows[0], rows[1:]
    col = {c: k for k, c in enumerate(head)}

    def setcell(r, c, v):
        body[r][col[c]] = v
        return text_of([head] + body)

    if case == "missing file":
        return None
    if case == "empty file":
        return ""
    if case == "binary file":
        return b"\x89PNG\r\n\x1a\n\x00\xff\xfe" * 40
    if case == "header only":
        return text_of([head])
    if case == "all failed":
        for r in body:
            r[col["status"]] = "failed: ERROR: told to fail"
        return text_of([head] + body)
    if case == "never steady":
        for r in body:
            r[col["steady"]] = "0"
        return text_of([head] + body)
    if case.startswith("no column "):
        k = col[case.split()[-1]]
        return text_of([r[:k] + r[k + 1:] for r in rows])
    if case == "non-numeric I":
        return setcell(len(body) // 2, "I", "abc")
    if case == "truncated":
        text = text_of(rows)
        return text[:text.index("\n", len(text) // 2) + 40]
    if case == "ragged row":
        body[len(body) // 2].append("0.5")
        return text_of([head] + body)
    if case in ("NaN I", "inf I"):
        return setcell(len(body) // 2, "I", case.split()[0].lower())
    if case == "NaN mu7_of_means":
        return setcell(len(body) // 2, "mu7_of_means", "nan")
    raise KeyError(case)


STRUCTURAL = ["missing file", "empty file", "binary file", "header only", "all failed", "no column I",
              "non-numeric I", "truncated", "ragged row"]
# (reader, the good table it breaks, argv with {} for the broken table, the cases it must refuse, those it warns of)
READERS = [
    ("figures --ds1", "ds1-fast", lambda p, o: commands.friction("figures", "--ds1", p, "--ds2", GOOD["ds2-fast"],
                                                                  "--out", o),
     STRUCTURAL + ["no column mu7_of_means"], ["NaN I", "inf I", "NaN mu7_of_means"]),
    ("figures --ds2", "ds2-fast", lambda p, o: commands.friction("figures", "--ds1", GOOD["ds1-fast"], "--ds2", p,
                                                                  "--out", o),
     STRUCTURAL + ["no column mu7_of_means"], ["NaN I", "inf I", "NaN mu7_of_means"]),
    ("paper_table --ds1", "ds1-fast", lambda p, o: commands.study("paper_table", "--ds1", p, "--ds2",
                                                                   GOOD["ds2-fast"]),
     STRUCTURAL + ["no column mu7_of_means", "never steady"], ["NaN I", "inf I", "NaN mu7_of_means"]),
    ("paper_table --ds2 --summary", "ds2-fast", lambda p, o: commands.study("paper_table", "--ds1", GOOD["ds1-fast"],
                                                                             "--ds2", p, "--summary"),
     STRUCTURAL + ["no column mu7_of_means", "never steady"], ["NaN I", "inf I", "NaN mu7_of_means"]),
    ("paper_table --paper-size", "ds1-paper-balances",
     lambda p, o: commands.study("paper_table", "--ds1", GOOD["ds1-fast"], "--ds2", GOOD["ds2-fast"], "--paper-size",
                                 p),
     STRUCTURAL + ["no column mu7_of_means", "never steady"], ["NaN I", "inf I", "NaN mu7_of_means"]),
    ("friction_measures", "ds1-fast", lambda p, o: commands.study("friction_measures", p), STRUCTURAL,
     ["NaN I", "inf I"]),
    ("friction_measures --targets", "ds1-fast", lambda p, o: commands.study("friction_measures", p, "--targets"),
     STRUCTURAL, ["NaN I", "inf I"]),
    ("compare_presets (cheap)", "ds1-fast", lambda p, o: commands.study("compare_presets", p,
                                                                         GOOD["ds1-paper-balances"]),
     STRUCTURAL, ["NaN I", "inf I"]),
    ("compare_presets (reference)", "ds1-paper-balances",
     lambda p, o: commands.study("compare_presets", GOOD["ds1-fast"], p), STRUCTURAL, ["NaN I", "inf I"]),
]


def last(out, err):
    lines = [ln for ln in (out + err).splitlines() if ln.strip()]
    return lines[-1][:170] if lines else ""


with tempfile.TemporaryDirectory() as tmp:
    figs = os.path.join(tmp, "figs")
    for reader, good, argv, refused, warned in READERS:
        for case in refused + warned:
            path = os.path.join(tmp, f"{good}-{case.replace(' ', '_')}.csv")
            content = broken(GOOD[good], case)
            if content is not None:
                with open(path, "wb") as f:
                    f.write(content if isinstance(content, bytes) else content.encode())
            rc, out, err = commands.run(argv(path, figs))
            if case in refused:
                ok = commands.one_line_error(rc, out, err, path)
                check(ok, f"{reader}, {case}: refused with one line naming the file ({last(out, err)})")
            else:
                ok = rc == 0 and "Traceback" not in out + err and any(
                    "warning" in ln and path in ln and "point" in ln and "left out" in ln for ln in err.splitlines())
                check(ok, f"{reader}, {case}: a warning naming the file and the point, the row left out "
                          f"(exit {rc}; {last('', err)})")
            if os.path.exists(path):
                os.remove(path)

    # a DS table that is not the paper's data set, or the CI's tiny preset, gives no verdicts against the paper
    for what, edit in (("the tiny preset", ("preset", "tiny")), ("DS2's table", ("dataset", "ds2"))):
        rows = cells(GOOD["ds1-fast"])
        k = rows[0].index(edit[0])
        for r in rows[1:]:
            r[k] = edit[1]
        path = os.path.join(tmp, "other.csv")
        with open(path, "w", newline="") as f:
            f.write(text_of(rows))
        rc, out, err = commands.run(commands.study("paper_table", "--ds1", path, "--ds2", GOOD["ds2-fast"]))
        check(commands.one_line_error(rc, out, err, path, "not ds1") and "| quantity |" not in out,
              f"paper_table --ds1 with {what}: refused, no verdicts ({last(out, err)})")
        rc, out, err = commands.run(commands.study("paper_table", "--ds1", path, "--ds2", GOOD["ds2-fast"],
                                                   "--any-table"))
        check(rc == 0 and "| quantity |" in out, f"... --any-table compares it anyway (exit {rc})")

    # the verdict a NaN cell moved: DS1 and DS2 agree in mu below I = 0.155
    path = os.path.join(tmp, "ds2-nan.csv")
    with open(path, "w", newline="") as f:
        f.write(broken(GOOD["ds2-fast"], "NaN mu7_of_means"))
    for ds2, what in ((GOOD["ds2-fast"], "the committed tables"), (path, "one of DS2's mu7 NaN")):
        rc, out, err = commands.run(commands.study("paper_table", "--ds1", GOOD["ds1-fast"], "--ds2", ds2,
                                                   "--summary"))
        line = next((ln for ln in out.splitlines() if ln.startswith("| DS1 ~ DS2 in mu below I")), "")
        check(rc == 0 and "| 0.155 (2 sigma or 2 %)" in line, f"{what}: DS1 ~ DS2 in mu below I = 0.155 ({line})")

# tableio's own messages: the file, the line and the column
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "t.csv")
    for text, needles in (("point,status,I\n0,ok,0.1\n1,ok,x\n", ("line 3", "column I", "'x' is not a number")),
                          ("point,status,I\n0,ok,0.1\n1,ok\n2,ok,0.3\n", ("line 3 has 2 cells", "header 3")),
                          ("point,status,I\n0,ok,0.1\n1,ok", ("line 3", "truncated")),
                          ("point,status,I\n0,ok,0.1\n1,ok,0.2", ("line 3", "without its last line break")),
                          ("point,status,point\n", ("repeated column name 'point'",)),
                          ("point,status\n0,ok\n", ("no column 'I'",))):
        with open(path, "w") as f:
            f.write(text)
        try:
            tableio.load(path)
            got = "no error"
        except tableio.TableError as e:
            got = str(e)
        check(got.startswith(path + ": ") and all(n in got for n in needles) and "\n" not in got,
              f"tableio: {text.splitlines()[-1]!r}: {got}")
    with open(path, "w") as f:
        f.write("point,status,steady,I,mu\n0,ok,1,0.3,\n1,failed: x,,,\n2,ok,1,0.1,0.5\n")
    t = tableio.load(path, finite=("mu",))
    check(list(t["point"]) == [2.0] and t.rows_read == 3 and t.rows_ok == 2 and len(t.warnings) == 1
          and "point 0 (I = 0.3) left out: mu = nan" in t.warnings[0],
          f"tableio.load: status ok rows sorted by I, an empty needed cell left out and named ({t.warnings})")
check.finish()
