"""A fit that fails is reported, never swallowed: friction.fits raises
FitError naming the fit and the reason (too few usable points, curve_fit's
own failure); `tools/friction figures` writes it as a line of fits.md and
draws no curve for it; the study's paper_table.py says it in the row
("fit failed: ...") and in --summary's cell instead of dropping them. The
tables: DS1 with only two of its points steady (three-parameter fits cannot
be made), DS2 as committed."""
import csv
import io
import os
import tempfile

import numpy as np
from friction import fits, plots, tableio

import commands
from checklist import Checklist

check = Checklist("test_fit_failures")
RESULTS = os.path.join(commands.ROOT, "results")
I = np.logspace(-3, 0, 8)

for name, fit, params in (("Jop fit", fits.jop, 3), ("Eq. 10 fit", fits.coordination, 3),
                          ("Eq. 11 fit", fits.solid_fraction, 2), ("power law", fits.power_law, 2),
                          ("two-slopes fit", fits.two_slopes, 4)):
    try:
        fit(I[:params - 1], I[:params - 1] + 1.0, 0.01 * np.ones(params - 1))
        got = "no error"
    except fits.FitError as e:
        got = str(e)
    check(got.startswith(name) and f"{params - 1} usable points for {params} parameters" in got,
          f"{name} on {params - 1} points: FitError ({got})")
try:
    fits.jop(I, np.full(len(I), np.nan), np.ones(len(I)))
    got = "no error"
except fits.FitError as e:
    got = str(e)
check("0 usable points" in got, f"a fit on non-finite values only: FitError ({got})")
real = fits.curve_fit
fits.curve_fit = lambda *a, **k: (_ for _ in ()).throw(RuntimeError("Optimal parameters not found: told so"))
try:
    fits.coordination(I, 4.0 - I, 0.01 * np.ones(len(I)))
    got = "no error"
except fits.FitError as e:
    got = str(e)
fits.curve_fit = real
check(got == "Eq. 10 fit: Optimal parameters not found: told so", f"curve_fit's RuntimeError: FitError ({got})")

with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(RESULTS, "ds1-fast.csv"), newline="") as f:
        rows = list(csv.reader(f))
    k = rows[0].index("steady")
    for r in rows[3:]:
        r[k] = "0"
    ds1 = os.path.join(tmp, "ds1-two-steady.csv")
    buf = io.StringIO()
    csv.writer(buf).writerows(rows)
    with open(ds1, "w", newline="") as f:
        f.write(buf.getvalue())
    ds2 = os.path.join(RESULTS, "ds2-fast.csv")

    out = os.path.join(tmp, "figs")
    rc, stdout, err = commands.run(commands.friction("figures", "--ds1", ds1, "--ds2", ds2, "--out", out))
    fitsmd = open(os.path.join(out, "fits.md")).read() if os.path.exists(os.path.join(out, "fits.md")) else ""
    for line in ("DS1 Jop fit failed: Jop fit: 2 usable points for 3 parameters",
                 "DS1 Eq. 10 fit failed: Eq. 10 fit: 2 usable points for 3 parameters",
                 "DS1 Z phi / I fit failed: two-slopes fit: 2 usable points for 4 parameters",
                 "DS2 Z = Z1 + Z2/(b + I) (Eq. 10): Z1 ="):
        check(rc == 0 and f"- {line}" in fitsmd, f"figures: fits.md says '{line}' (exit {rc})")
    data = {"ds1": tableio.load(ds1, plots.NEED, plots.NUMBERS), "ds2": tableio.load(ds2, plots.NEED, plots.NUMBERS)}
    report, drawn = plots.figures(data, os.path.join(tmp, "figs2"))
    labels = [label for _, label, _, _ in drawn["fig4"]]
    check("Jop fit" not in labels and "Eq. 11 fit" in labels, f"figures: no Jop curve drawn, Eq. 11's is ({labels})")
    check(report == [line[2:] for line in fitsmd.splitlines()[2:]], "figures: fits.md is the report, line for line")

    rc, stdout, err = commands.run(commands.study("paper_table", "--ds1", ds1, "--ds2", ds2))
    table = {ln.split(" | ")[0].lstrip("| "): ln for ln in stdout.splitlines() if ln.startswith("| ")}
    for row, why in (("Jop fit mu1, mu2, I0 (DS1)", "fit failed: Jop fit: 2 usable points for 3 parameters"),
                     ("Eq. 10 Z1, Z2, b (DS1)", "fit failed: Eq. 10 fit: 2 usable points for 3 parameters"),
                     ("Z phi/I slopes, crossing (DS1)", "fit failed: two-slopes fit: 2 usable points")):
        check(rc == 0 and why in table.get(row, ""), f"paper_table: the row '{row}' says {why!r} "
                                                     f"({table.get(row, 'row missing')[:150]})")
    check("Z1 + Z2/b: fit failed" in table.get("quasi-static Z (DS1)", ""), "paper_table: the Z row says its fit failed")
    check("Jop fit mu1, mu2, I0 (DS2)" in table and "fit failed" not in table["Jop fit mu1, mu2, I0 (DS2)"],
          "paper_table: DS2's fits are made")
    rc, stdout, err = commands.run(commands.study("paper_table", "--ds1", ds1, "--ds2", ds2, "--summary"))
    line = next((ln for ln in stdout.splitlines() if ln.startswith("| Jop fit")), "")
    check(rc == 0 and "| fit failed: Jop fit: 2 usable points for 3 parameters" in line,
          f"paper_table --summary: DS1's Jop cell says why ({line[:150]})")
check.finish()
