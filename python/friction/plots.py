"""Figures 3b-8 of Hurley & Andrade (2015) and their fits, from two sweep
tables (DS1 and DS2; tableio.load's column arrays).

figures() draws fig3b.png ... fig8.png into a directory and returns the
report (the lines of fits.md) and, per figure, what it drew: every line and
errorbar series read back from the axes (drawn()), so that tests compare the
plotted numbers with the table's columns. Points with steady = 0 are drawn
hollow and left out of the fits. The x axis is the measured inertial number
(compute dissipation's I); mu is Eq. 7's ratio of time means,
sigma_yx / sigma_yy (the paper's). A fit that fails is one line of the
report ("... failed: reason"), drawn nowhere.
"""
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import fits  # noqa: E402
from .engine import RESTITUTION  # noqa: E402
from .errors import FrictionError  # noqa: E402
from .scene import SCENE  # noqa: E402
from .stats import steady  # noqa: E402
from .sweep.config import DATASETS  # noqa: E402

STYLE = {"ds1": dict(color="C0", marker="o", ls="--", label="DS1"),
         "ds2": dict(color="C3", marker="s", ls="-", label="DS2")}
INERTIAL_MIN_I = 0.05  # power laws fitted from here up (above the quasi-static, slope-1 part)
# the table columns the figures draw or fit (must be finite in a row that is drawn)
NUMBERS = ("I", "steady", "mu7_of_means", "mu7_of_means_err", "mu_wall", "mu_wall_err", "phi", "phi_err",
           "mu6_of_means", "mu6_paper", "mu_n", "mu_s", "Z", "Z_err", "gn_norm", "gn_norm_err", "gs_norm",
           "gs_norm_err", "zphi_over_i", "zphi_over_i_err", "stiffness", "gstar", "dt", "e_ref")
NEED = NUMBERS + ("preset", "dataset")


class Figures:
    """One set of figures: the tables, the caption, the fits (each made once,
    a fits.FitError kept as its result) and what was drawn."""

    def __init__(self, data, out):
        self.data, self.out = data, out
        self.caption = caption(data)
        self.fitted = {}
        self.drawn = {}

    def fit(self, key, fn, *args):
        if key not in self.fitted:
            try:
                self.fitted[key] = fn(*args)
            except fits.FitError as e:
                self.fitted[key] = e
        return self.fitted[key]

    def save(self, fig, name):
        if self.caption:
            fig.text(0.01, 0.005, self.caption, fontsize=6, color="0.3", va="bottom")
        fig.tight_layout(rect=(0, 0.06, 1, 1))
        fig.savefig(os.path.join(self.out, name + ".png"), dpi=150)
        self.drawn[name] = drawn(fig)
        plt.close(fig)


def ok(f):
    """True for a fit's result, False for a FitError."""
    return not isinstance(f, fits.FitError)


def described(f, title, failed):
    """The report line of a fit: its parameters, or `failed: reason`."""
    return fits.describe(title, f) if ok(f) else f"{failed}: {f}"


def drawn(fig):
    """[(axes title, series label, x, y)] of every errorbar series and line
    in fig (inset axes included), errorbars first; a series drawn without a
    label has label None."""
    out = []
    for ax in fig.axes:
        title = ax.get_title()
        parts = set()
        for c in ax.containers:
            if hasattr(c, "lines") and c.lines and c.lines[0] is not None:
                parts.add(c.lines[0])
                parts.update(c.lines[1] or ())
                line = c.lines[0]
                out.append((title, c.get_label(), np.asarray(line.get_xdata(), float),
                            np.asarray(line.get_ydata(), float)))
        for line in ax.lines:
            if line not in parts:
                label = line.get_label()
                out.append((title, None if label.startswith("_") else label,
                            np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)))
    return out


def errorbars(ax, d, y, name, steady_only=False, **kw):
    st = STYLE[name]
    s = d["steady"] == 1
    yerr = d.get(y + "_err")
    ax.errorbar(d["I"][s], d[y][s], yerr=None if yerr is None else yerr[s], fmt=st["marker"], color=st["color"],
                ms=4, capsize=2, label=kw.pop("label", st["label"]), **kw)
    if not steady_only and np.any(~s):
        ax.errorbar(d["I"][~s], d[y][~s], yerr=None if yerr is None else yerr[~s], fmt=st["marker"], mfc="none",
                    color=st["color"], ms=4, capsize=2)


def decorate(ax, ylabel, title, legend=7):
    """Log I axis, labels, legend, title: every panel's finish."""
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=legend)
    ax.set_title(title, fontsize=9)


def ax_inset(ax):
    return ax.inset_axes([0.1, 0.47, 0.45, 0.42])


def caption(data):
    """Which preset made each table, how many of its points are steady (hollow:
    not steady) and, where the table's data set is one of the sweep's, how
    many of the data set's points the table has."""
    parts = []
    for name, d in data.items():
        preset = d["preset"][0] if "preset" in d and len(d["preset"]) else "?"
        ds = d["dataset"][0] if "dataset" in d and len(d["dataset"]) else name
        of = f" (of the data set's {len(DATASETS[ds]['I'])})" if ds in DATASETS else ""
        parts.append(f"{STYLE[name]['label']}: {preset} preset, {int(np.sum(d['steady'] == 1))} of "
                     f"{len(d['steady'])} points steady{of}")
    return "\n".join(parts) + " (hollow: not steady)"


def restitution_curve(kn, dt, gamman, root):
    """(v*, e) of friction-restitution --curve; FrictionError when it cannot be run."""
    d, rho = SCENE["d"], SCENE["rho"]
    cmd = [RESTITUTION, "--kn", repr(kn), "--rho", repr(rho), "--d", repr(d), "--dt", repr(dt), "--gamman",
           repr(gamman), "--curve", repr(1e-5 / root), repr(0.1 / root), "40"]
    try:
        res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
    except OSError as e:
        raise FrictionError(f"{RESTITUTION} cannot be run ({e.strerror or e}): build it (tools/build.sh) or set "
                            "FRICTION_RESTITUTION") from None
    if res.returncode != 0:
        raise FrictionError(f"{RESTITUTION} failed (exit {res.returncode}): {res.stderr.strip()[-200:]}")
    rows = [line.split(",") for line in res.stdout.splitlines()[2:]]
    return [float(r[1]) for r in rows], [float(r[2]) for r in rows]


def fig3b(F):
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    d, rho = SCENE["d"], SCENE["rho"]
    for name, t in F.data.items():
        kn = SCENE["P"] * t["stiffness"][0] ** 1.5
        root = math.sqrt(rho / kn)
        st = STYLE[name]
        # one curve per time step of the table (preset quick: two), each with its own gamma*
        steps = sorted({(float(dt), float(g)) for dt, g in zip(t["dt"], t["gstar"])})
        for j, (dt, gstar) in enumerate(steps):
            vstar, e = restitution_curve(kn, dt, gstar / (d * d * root), root)
            at = f", dt {dt:.3g}" if len(steps) > 1 else ""
            ax.semilogx(vstar, e, ls=st["ls"], color=st["color"], alpha=1.0 if j == 0 else 0.55,
                        label=f"{st['label']}: e = {t['e_ref'][0]:g} at v = sqrt(P/rho), gamma* = {gstar:.3g}{at}")
        ax.axvline(math.sqrt(SCENE["P"] / kn), color="0.7", lw=0.8)
    ax.set_xlabel(r"$v_c\sqrt{\rho/k_n}$")
    ax.set_ylabel("e")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=6)
    ax.set_title("3b: restitution of a head-on collision", fontsize=9)
    F.save(fig, "fig3b")


def fig4(F, report):
    d = F.data["ds1"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.5))
    errorbars(a, d, "mu7_of_means", "ds1")
    errorbars(a, d, "mu_wall", "ds1", label="DS1, walls", alpha=0.4)
    xs = np.logspace(math.log10(d["I"].min()), math.log10(d["I"].max()), 100)
    f = F.fit("ds1 jop", fits.jop, *steady(d, "I", "mu7_of_means", "mu7_of_means_err"))
    report.append(described(f, "DS1 mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I) (Jop)", "DS1 Jop fit failed"))
    if ok(f):
        a.plot(xs, fits.jop_model(xs, *[f["params"][k] for k in ("mu1", "mu2", "I0")]), "k--", lw=1, label="Jop fit")
    decorate(a, r"$\mu = \sigma_{yx}/\sigma_{yy}$", "4a: effective friction")
    errorbars(b, d, "phi", "ds1")
    f = F.fit("ds1 phi", fits.solid_fraction, *steady(d, "I", "phi", "phi_err"))  # reported with fig7's
    if ok(f):
        b.plot(xs, fits.phi_model(xs, f["params"]["phi_max"], f["params"]["m"]), "k--", lw=1, label="Eq. 11 fit")
    decorate(b, r"$\phi$", "4b: solid fraction")
    F.save(fig, "fig4")


def fig5(F, report):
    d = F.data["ds1"]
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    errorbars(ax, d, "mu7_of_means", "ds1", label="Eq. 7 (stress)")
    s = d["steady"] == 1
    ax.plot(d["I"][s], d["mu6_of_means"][s], "k^", ms=4, mfc="none", label="Eq. 6, all contact work")
    ax.plot(d["I"][s], d["mu6_paper"][s], "gv", ms=4, mfc="none", label=r"Eq. 6, paper's $|F_t||v_t|$")
    if "mu_total_of_means" in d:  # tables with the kinetic stress
        tot = d["mu_total_window"] if "mu_total_window" in d and np.all(np.isfinite(d["mu_total_window"])) \
            else d["mu_total_of_means"]
        ax.plot(d["I"][s], tot[s], "r-", lw=1, label="total stress (contact + kinetic)")
    decorate(ax, r"$\mu$", "5: energy balance (Eq. 6) vs stress (Eq. 7), DS1")
    F.save(fig, "fig5")
    if np.any(s):
        rel6 = d["mu6_of_means"][s] / d["mu7_of_means"][s] - 1
        relp = d["mu6_paper"][s] / d["mu7_of_means"][s] - 1
        report.append(f"DS1 Eq. 6 (all contact work) / Eq. 7 - 1: median {np.median(rel6):+.3f}, "
                      f"max |.| {np.max(np.abs(rel6)):.3f} over {s.sum()} steady points; paper's form: "
                      f"median {np.median(relp):+.3f}, range {relp.min():+.3f} .. {relp.max():+.3f}")


def fig6(F):
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.5))
    for name, d in F.data.items():
        st = STYLE[name]
        s = d["steady"] == 1
        a.plot(d["I"][s], d["mu_n"][s], color=st["color"], ls=st["ls"], marker="o", ms=3,
               label=rf"{st['label']} $\mu_n$")
        a.plot(d["I"][s], d["mu_s"][s], color=st["color"], ls=st["ls"], marker="s", ms=3, mfc="none",
               label=rf"{st['label']} $\mu_s$")
        errorbars(b, d, "mu7_of_means", name)
    decorate(a, r"$\mu_n$, $\mu_s$ (Eq. 9)", "6a: viscous and sliding parts")
    decorate(b, r"$\mu$ (Eq. 7)", "6b: total friction")
    F.save(fig, "fig6")


def power_law(F, name, d, col, lo):
    """The power law of col over the steady points with I >= lo (made once)."""
    keep = (d["steady"] == 1) & (d["I"] >= lo)
    return F.fit(f"{name} {col} {lo:g}", fits.power_law, d["I"][keep], d[col][keep], d[col + "_err"][keep]), keep


def fig7(F, report):
    fig, axes = plt.subplots(2, 2, figsize=(8, 6.5))
    (a, b), (c, dd) = axes
    inset = ax_inset(c)
    for name, d in F.data.items():
        st = STYLE[name]
        xs = np.logspace(math.log10(d["I"].min()), math.log10(d["I"].max()), 100)
        errorbars(a, d, "Z", name)
        f = F.fit(f"{name} Z", fits.coordination, *steady(d, "I", "Z", "Z_err"))
        report.append(described(f, f"{st['label']} Z = Z1 + Z2/(b + I) (Eq. 10)", f"{st['label']} Eq. 10 fit failed"))
        if ok(f):
            a.plot(xs, fits.coordination_model(xs, *[f["params"][k] for k in ("Z1", "Z2", "b")]), color=st["color"],
                   ls=st["ls"], lw=1)
        errorbars(b, d, "phi", name)
        f = F.fit(f"{name} phi", fits.solid_fraction, *steady(d, "I", "phi", "phi_err"))
        report.append(described(f, f"{st['label']} phi = phi_max - m I (Eq. 11)", f"{st['label']} Eq. 11 fit failed"))
        if ok(f):
            b.plot(xs, fits.phi_model(xs, f["params"]["phi_max"], f["params"]["m"]), color=st["color"], ls=st["ls"],
                   lw=1)
        for col, mk, lab in (("gn_norm", "o", r"$\Gamma_n$"), ("gs_norm", "s", r"$\Gamma_s$")):
            s = d["steady"] == 1
            c.plot(d["I"][s], d[col][s], color=st["color"], marker=mk, ls="none", ms=3,
                   label=f"{st['label']} {lab}")
            # the paper's inset: log-log, with the power law fitted over I >= INERTIAL_MIN_I
            inset.plot(d["I"][s], d[col][s], color=st["color"], marker=mk, ls="none", ms=2,
                       mfc="none" if col == "gs_norm" else st["color"])
            f, keep = power_law(F, name, d, col, INERTIAL_MIN_I)  # reported with fig8's
            if ok(f):
                xs2 = np.logspace(math.log10(d["I"][keep].min()), math.log10(d["I"][keep].max()), 20)
                inset.plot(xs2, f["params"]["A"] * xs2 ** f["params"]["alpha"], color=st["color"], ls=st["ls"],
                           lw=0.8)
                inset.text(xs2[0], f["params"]["A"] * xs2[0] ** f["params"]["alpha"] * (3 if col == "gs_norm" else 0.3),
                           f"{f['params']['alpha']:.2f}", color=st["color"], fontsize=5)
        errorbars(dd, d, "zphi_over_i", name)
        f = F.fit(f"{name} zphi", fits.two_slopes, *steady(d, "I", "zphi_over_i", "zphi_over_i_err"))
        report.append(described(f, f"{st['label']} Z phi / I: two power laws, slopes s1, s2, crossing Ic",
                                f"{st['label']} Z phi / I fit failed"))
        if ok(f):
            p = f["params"]
            dd.plot(xs, np.exp(fits.two_slopes_model(np.log(xs), p["c"], p["s1"], p["s2"], p["logIc"])),
                    color=st["color"], ls=st["ls"], lw=1)
    inset.set_xscale("log")
    inset.set_yscale("log")
    inset.tick_params(labelsize=5)
    inset.set_title(f"log-log, fits I >= {INERTIAL_MIN_I:g}", fontsize=5)
    for ax, lab, t in ((a, "Z", "7a: coordination number"), (b, r"$\phi$", "7b: solid fraction"),
                       (c, r"$\langle\Gamma\rangle/\tilde\Gamma$", "7c: dissipation rates"),
                       (dd, r"$Z\phi/I$", "7d: dilation term")):
        decorate(ax, lab, t, legend=6)
    dd.set_yscale("log")
    c.legend(fontsize=6, loc="center right")
    F.save(fig, "fig7")


def fig8(F, report):
    fig, ax = plt.subplots(figsize=(4.8, 3.8))
    for name, d in F.data.items():
        st = STYLE[name]
        s = d["steady"] == 1
        for col, mk, lab in (("gn_norm", "o", "n"), ("gs_norm", "s", "s")):
            ax.errorbar(d["I"][s], d[col][s], yerr=d[col + "_err"][s], fmt=mk, color=st["color"], ms=3,
                        mfc="none" if col == "gs_norm" else st["color"], label=rf"{st['label']} $\Gamma_{lab}$")
            for lo, draw in ((0.0, False), (INERTIAL_MIN_I, True)):
                f, keep = power_law(F, name, d, col, lo)
                report.append(described(f, f"{st['label']} <Gamma_{lab}>/Gamma~ = A I^alpha, I >= {lo:g}",
                                        f"{st['label']} power law of Gamma_{lab} (I >= {lo:g}) failed"))
                if ok(f) and draw:
                    xs = np.logspace(math.log10(d["I"][keep].min()), math.log10(d["I"][keep].max()), 20)
                    ax.plot(xs, f["params"]["A"] * xs ** f["params"]["alpha"], color=st["color"], ls=st["ls"],
                            lw=0.8)
    d = F.data["ds1"]
    s = d["steady"] == 1
    if np.any(s):  # slope-1 guide through the lowest-I sliding point (the quasi-static trend)
        i0 = np.argmin(d["I"][s])
        xs = np.array([d["I"][s][i0], d["I"][s][i0] * 30])
        ax.plot(xs, d["gs_norm"][s][i0] * xs / xs[0], "k:", lw=1.2, label=r"$\propto I$")
    ax.set_yscale("log")
    decorate(ax, r"$\langle\Gamma\rangle/\tilde\Gamma$", "8: dissipation rates (log-log)", legend=6)
    F.save(fig, "fig8")


def figures(data, out):
    """Draws fig3b ... fig8 of data {"ds1": table, "ds2": table} (each with
    at least one row) into the directory out -> (report lines, {figure:
    drawn(fig)})."""
    os.makedirs(out, exist_ok=True)
    F = Figures(data, out)
    report = []
    fig3b(F)
    fig4(F, report)
    fig5(F, report)
    fig6(F)
    fig7(F, report)
    fig8(F, report)
    for name, d in data.items():
        s = d["steady"] == 1
        lo = np.argmin(d["I"])
        report.append(f"{STYLE[name]['label']}: {s.sum()} of {len(s)} points steady; lowest I {d['I'][lo]:.3g}: "
                      f"phi {d['phi'][lo]:.4f}, Z {d['Z'][lo]:.3f}, mu {d['mu7_of_means'][lo]:.4f}")
    return report, F.drawn
