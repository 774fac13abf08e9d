"""`tools/friction figures` on the committed sweep tables (results/ds*-reduced.csv,
which have unsteady points): every figure and fits.md are written, and what
each figure drew is the table's numbers. plots.figures() returns every
series read back from the axes (plots.drawn); each is compared with the
table's columns at the steady points (filled markers) and at the others
(hollow), each fitted curve with its model at the fit's parameters, and
fits.md's parameters with the fits made here."""
import os
import shutil
import tempfile

import numpy as np
from friction import fits, plots, tableio
from friction.stats import steady

import commands
from checklist import Checklist

check = Checklist("test_figures")
RESULTS = os.path.join(commands.ROOT, "results")
PATHS = {"ds1": os.path.join(RESULTS, "ds1-reduced.csv"), "ds2": os.path.join(RESULTS, "ds2-reduced.csv")}

out = tempfile.mkdtemp(prefix="friction-figures-")
try:
    rc, stdout, err = commands.run(commands.friction("figures", "--ds1", PATHS["ds1"], "--ds2", PATHS["ds2"],
                                                     "--out", out))
    check(rc == 0 and "Traceback" not in err, f"figures exit 0 ({err.strip()[-200:]})")
    for name in ("fig3b", "fig4", "fig5", "fig6", "fig7", "fig8"):
        path = os.path.join(out, name + ".png")
        size = os.path.getsize(path) if os.path.exists(path) else 0
        check(size > 10000, f"{name}.png written ({size} bytes)")
    fitsmd = open(os.path.join(out, "fits.md")).read() if os.path.exists(os.path.join(out, "fits.md")) else ""
    for key in ("(Jop)", "(Eq. 10)", "(Eq. 11)", "crossing Ic", "A I^alpha"):
        check(key in fitsmd and "failed" not in fitsmd, f"fits.md reports {key}")

    data = {k: tableio.load(p, plots.NEED, plots.NUMBERS) for k, p in PATHS.items()}
    report, drawn = plots.figures(data, os.path.join(out, "again"))
    check(report == [line[2:] for line in fitsmd.splitlines()[2:]], "the report is fits.md, line for line")

    def series(fig, title, label):
        """(x, y) of the one series of that label on the axes whose title starts with `title`."""
        got = [(x, y) for t, lab, x, y in drawn[fig] if t.startswith(title) and lab == label]
        return got[0] if len(got) == 1 else (np.array([np.nan]), np.array([np.nan]))

    def same(fig, title, label, x, y):
        gx, gy = series(fig, title, label)
        ok = np.array_equal(gx, x) and np.array_equal(gy, y)
        check(ok, f"{fig} '{title}' {label}: the {len(x)} points drawn are the table's"
                  + ("" if ok else f" (drawn {gx[:3]} {gy[:3]}, table {x[:3]} {y[:3]})"))

    for name, d in data.items():
        s, lab = d["steady"] == 1, name.upper()
        check(0 < s.sum() < len(s), f"{lab}: steady and unsteady points both in the table ({s.sum()} of {len(s)})")
        same("fig6", "6a", f"{lab} $\\mu_n$", d["I"][s], d["mu_n"][s])
        same("fig6", "6a", f"{lab} $\\mu_s$", d["I"][s], d["mu_s"][s])
        same("fig6", "6b", lab, d["I"][s], d["mu7_of_means"][s])
        same("fig7", "7a", lab, d["I"][s], d["Z"][s])
        same("fig7", "7b", lab, d["I"][s], d["phi"][s])
        same("fig7", "7c", f"{lab} $\\Gamma_n$", d["I"][s], d["gn_norm"][s])
        same("fig7", "7c", f"{lab} $\\Gamma_s$", d["I"][s], d["gs_norm"][s])
        same("fig7", "7d", lab, d["I"][s], d["zphi_over_i"][s])
        same("fig8", "8", f"{lab} $\\Gamma_n$", d["I"][s], d["gn_norm"][s])
        same("fig8", "8", f"{lab} $\\Gamma_s$", d["I"][s], d["gs_norm"][s])
        hollow = [(x, y) for t, label, x, y in drawn["fig7"]
                  if t.startswith("7a") and label is None and len(x) == (~s).sum()]
        check(any(np.array_equal(x, d["I"][~s]) and np.array_equal(y, d["Z"][~s]) for x, y in hollow),
              f"fig7 '7a' {lab}: the unsteady points drawn hollow are the table's")
        f = fits.coordination(*steady(d, "I", "Z", "Z_err"))
        check(fits.describe(f"{lab} Z = Z1 + Z2/(b + I) (Eq. 10)", f) in report, f"fits.md: {lab}'s Eq. 10 parameters")
        curves = [(x, y) for t, label, x, y in drawn["fig7"] if t.startswith("7a") and label is None and len(x) == 100]
        model = [np.allclose(y, fits.coordination_model(x, *[f["params"][k] for k in ("Z1", "Z2", "b")]), rtol=1e-12)
                 for x, y in curves]
        check(sum(model) == 1, f"fig7 '7a': {lab}'s Eq. 10 curve is the model at the fitted parameters")

    d, s = data["ds1"], data["ds1"]["steady"] == 1
    same("fig4", "4a", "DS1", d["I"][s], d["mu7_of_means"][s])
    same("fig4", "4a", "DS1, walls", d["I"][s], d["mu_wall"][s])
    same("fig4", "4b", "DS1", d["I"][s], d["phi"][s])
    same("fig5", "5", "Eq. 7 (stress)", d["I"][s], d["mu7_of_means"][s])
    same("fig5", "5", "Eq. 6, all contact work", d["I"][s], d["mu6_of_means"][s])
    same("fig5", "5", "Eq. 6, paper's $|F_t||v_t|$", d["I"][s], d["mu6_paper"][s])
    f = fits.jop(*steady(d, "I", "mu7_of_means", "mu7_of_means_err"))
    x, y = series("fig4", "4a", "Jop fit")
    check(len(x) == 100 and np.allclose(y, fits.jop_model(x, *[f["params"][k] for k in ("mu1", "mu2", "I0")]),
                                        rtol=1e-12), "fig4: the Jop curve is the model at the fitted parameters")
    check(fits.describe("DS1 mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I) (Jop)", f) in report, "fits.md: the Jop parameters")
    for t, label, x, y in drawn["fig3b"]:
        if label and label.startswith("DS"):
            dd = data[label[:3].lower()]
            check(f"e = {dd['e_ref'][0]:g} at" in label and f"gamma* = {dd['gstar'][0]:.3g}" in label
                  and np.all((y >= 0) & (y <= 1)) and len(x) > 10,
                  f"fig3b: {label[:3]}'s e(v) curve, its e_ref and gamma*")
finally:
    shutil.rmtree(out)
check.finish()
