#!/usr/bin/python3
"""Figures 3b-8 of Hurley & Andrade (2015) and the fits, from sweep tables.

  /usr/bin/python3 tools/figures.py --ds1 results/ds1-reduced.csv --ds2 results/ds2-reduced.csv \
      --out results/figures-reduced

Writes fig3b.png ... fig8.png and fits.md (the fit parameters with their
uncertainties) into --out. Points with steady = 0 (tools/sweep.py) are drawn
hollow and left out of the fits. The x axis is the measured inertial number
(compute dissipation's I, the sample mean of gammadot d / sqrt(sigma_yy / rho)).
mu is Eq. 7's ratio of time means, sigma_yx / sigma_yy (the paper's).
"""
import argparse
import csv
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fits  # noqa: E402
import sweep_config as cfg  # noqa: E402
from friction_env import RESTITUTION  # noqa: E402
STYLE = {"ds1": dict(color="C0", marker="o", ls="--", label="DS1"),
         "ds2": dict(color="C3", marker="s", ls="-", label="DS2")}


def load(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    out = {}
    for k in rows[0] if rows else []:
        try:  # an empty cell (a column the older segments lack) is NaN
            out[k] = np.array([float(r[k]) if r[k] != "" else np.nan for r in rows])
        except ValueError:
            out[k] = np.array([r[k] for r in rows])
    order = np.argsort(out["I"]) if rows else []
    return {k: v[order] for k, v in out.items()}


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


CAPTION = [""]  # the caption line every figure carries (main() sets it from the tables)


def save(fig, out, name):
    if CAPTION[0]:
        fig.text(0.01, 0.005, CAPTION[0], fontsize=6, color="0.3", va="bottom")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out, name + ".png"), dpi=150)
    plt.close(fig)


INERTIAL_MIN_I = 0.05  # power laws fitted from here up (above the quasi-static, slope-1 part)


def ax_inset(ax):
    return ax.inset_axes([0.1, 0.47, 0.45, 0.42])


def caption(data):
    """Which preset made each table, how many of its points are steady (hollow:
    not steady) and, where the table's data set is one of sweep_config's, how
    many of the data set's points the table has."""
    parts = []
    for name, d in data.items():
        preset = d["preset"][0] if "preset" in d and len(d["preset"]) else "?"
        ds = d["dataset"][0] if "dataset" in d and len(d["dataset"]) else name
        of = f" (of the data set's {len(cfg.DATASETS[ds]['I'])})" if ds in cfg.DATASETS else ""
        parts.append(f"{STYLE[name]['label']}: {preset} preset, {int(np.sum(d['steady'] == 1))} of "
                     f"{len(d['steady'])} points steady{of}")
    return "\n".join(parts) + " (hollow: not steady)"


def steady(d, *keys):
    s = d["steady"] == 1
    return [d[k][s] for k in keys]


def fig3b(data, out):
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    d, rho = cfg.SCENE["d"], cfg.SCENE["rho"]
    for name, t in data.items():
        kn = cfg.SCENE["P"] * t["stiffness"][0] ** 1.5
        root = math.sqrt(rho / kn)
        gamman = t["gstar"][0] / (d * d * root)
        res = subprocess.run([RESTITUTION, "--kn", repr(kn), "--rho", repr(rho), "--d", repr(d), "--dt",
                              repr(t["dt"][0]), "--gamman", repr(gamman), "--curve", repr(1e-5 / root),
                              repr(0.1 / root), "40"], stdout=subprocess.PIPE, text=True, errors="replace", check=True)
        rows = [l.split(",") for l in res.stdout.splitlines()[2:]]
        vstar = [float(r[1]) for r in rows]
        e = [float(r[2]) for r in rows]
        st = STYLE[name]
        ax.semilogx(vstar, e, ls=st["ls"], color=st["color"],
                    label=f"{st['label']}: e = {t['e_ref'][0]:g} at v = sqrt(P/rho), gamma* = {t['gstar'][0]:.3g}")
        ax.axvline(math.sqrt(cfg.SCENE["P"] / kn), color="0.7", lw=0.8)
    ax.set_xlabel(r"$v_c\sqrt{\rho/k_n}$")
    ax.set_ylabel("e")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=6)
    ax.set_title("3b: restitution of a head-on collision", fontsize=9)
    save(fig, out, "fig3b")


def fig4(data, out, report):
    d = data["ds1"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.5))
    errorbars(a, d, "mu7_of_means", "ds1")
    errorbars(a, d, "mu_wall", "ds1", label="DS1, walls", alpha=0.4)
    I, mu, err = steady(d, "I", "mu7_of_means", "mu7_of_means_err")
    xs = np.logspace(math.log10(d["I"].min()), math.log10(d["I"].max()), 100)
    try:
        f = fits.jop(I, mu, err)
        report.append(fits.describe("DS1 mu(I) = mu1 + (mu2 - mu1)/(1 + I0/I) (Jop)", f))
        a.plot(xs, fits.jop_model(xs, *[f["params"][k] for k in ("mu1", "mu2", "I0")]), "k--", lw=1, label="Jop fit")
    except Exception as e:  # noqa: BLE001
        report.append(f"DS1 Jop fit failed: {e}")
    decorate(a, r"$\mu = \sigma_{yx}/\sigma_{yy}$", "4a: effective friction")
    errorbars(b, d, "phi", "ds1")
    I, phi, err = steady(d, "I", "phi", "phi_err")
    try:
        f = fits.solid_fraction(I, phi, err)
        b.plot(xs, fits.phi_model(xs, f["params"]["phi_max"], f["params"]["m"]), "k--", lw=1, label="Eq. 11 fit")
    except Exception:  # noqa: BLE001
        pass
    decorate(b, r"$\phi$", "4b: solid fraction")
    save(fig, out, "fig4")


def fig5(data, out, report):
    d = data["ds1"]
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
    save(fig, out, "fig5")
    if np.any(s):
        rel6 = d["mu6_of_means"][s] / d["mu7_of_means"][s] - 1
        relp = d["mu6_paper"][s] / d["mu7_of_means"][s] - 1
        report.append(f"DS1 Eq. 6 (all contact work) / Eq. 7 - 1: median {np.median(rel6):+.3f}, "
                      f"max |.| {np.max(np.abs(rel6)):.3f} over {s.sum()} steady points; paper's form: "
                      f"median {np.median(relp):+.3f}, range {relp.min():+.3f} .. {relp.max():+.3f}")


def fig6(data, out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.5))
    for name, d in data.items():
        st = STYLE[name]
        s = d["steady"] == 1
        a.plot(d["I"][s], d["mu_n"][s], color=st["color"], ls=st["ls"], marker="o", ms=3,
               label=rf"{st['label']} $\mu_n$")
        a.plot(d["I"][s], d["mu_s"][s], color=st["color"], ls=st["ls"], marker="s", ms=3, mfc="none",
               label=rf"{st['label']} $\mu_s$")
        errorbars(b, d, "mu7_of_means", name)
    decorate(a, r"$\mu_n$, $\mu_s$ (Eq. 9)", "6a: viscous and sliding parts")
    decorate(b, r"$\mu$ (Eq. 7)", "6b: total friction")
    save(fig, out, "fig6")


def fig7(data, out, report):
    fig, axes = plt.subplots(2, 2, figsize=(8, 6.5))
    (a, b), (c, dd) = axes
    inset = ax_inset(c)
    for name, d in data.items():
        st = STYLE[name]
        xs = np.logspace(math.log10(d["I"].min()), math.log10(d["I"].max()), 100)
        errorbars(a, d, "Z", name)
        I, Z, err = steady(d, "I", "Z", "Z_err")
        try:
            f = fits.coordination(I, Z, err)
            report.append(fits.describe(f"{st['label']} Z = Z1 + Z2/(b + I) (Eq. 10)", f))
            a.plot(xs, fits.coordination_model(xs, *[f["params"][k] for k in ("Z1", "Z2", "b")]), color=st["color"],
                   ls=st["ls"], lw=1)
        except Exception as e:  # noqa: BLE001
            report.append(f"{st['label']} Eq. 10 fit failed: {e}")
        errorbars(b, d, "phi", name)
        I, phi, err = steady(d, "I", "phi", "phi_err")
        try:
            f = fits.solid_fraction(I, phi, err)
            report.append(fits.describe(f"{st['label']} phi = phi_max - m I (Eq. 11)", f))
            b.plot(xs, fits.phi_model(xs, f["params"]["phi_max"], f["params"]["m"]), color=st["color"], ls=st["ls"],
                   lw=1)
        except Exception as e:  # noqa: BLE001
            report.append(f"{st['label']} Eq. 11 fit failed: {e}")
        for col, mk, lab in (("gn_norm", "o", r"$\Gamma_n$"), ("gs_norm", "s", r"$\Gamma_s$")):
            s = d["steady"] == 1
            c.plot(d["I"][s], d[col][s], color=st["color"], marker=mk, ls="none", ms=3,
                   label=f"{st['label']} {lab}")
            # the paper's inset: log-log, with the power law fitted over I >= INERTIAL_MIN_I
            inset.plot(d["I"][s], d[col][s], color=st["color"], marker=mk, ls="none", ms=2,
                       mfc="none" if col == "gs_norm" else st["color"])
            keep = s & (d["I"] >= INERTIAL_MIN_I)
            try:
                f = fits.power_law(d["I"][keep], d[col][keep], d[col + "_err"][keep])
                xs2 = np.logspace(math.log10(d["I"][keep].min()), math.log10(d["I"][keep].max()), 20)
                inset.plot(xs2, f["params"]["A"] * xs2 ** f["params"]["alpha"], color=st["color"], ls=st["ls"],
                           lw=0.8)
                inset.text(xs2[0], f["params"]["A"] * xs2[0] ** f["params"]["alpha"] * (3 if col == "gs_norm" else 0.3),
                           f"{f['params']['alpha']:.2f}", color=st["color"], fontsize=5)
            except Exception:  # noqa: BLE001 (the fit is reported by fig8)
                pass
        errorbars(dd, d, "zphi_over_i", name)
        I, y, err = steady(d, "I", "zphi_over_i", "zphi_over_i_err")
        try:
            f = fits.two_slopes(I, y, err)
            report.append(fits.describe(f"{st['label']} Z phi / I: two power laws, slopes s1, s2, crossing Ic", f))
            p = f["params"]
            dd.plot(xs, np.exp(fits.two_slopes_model(np.log(xs), p["c"], p["s1"], p["s2"], p["logIc"])),
                    color=st["color"], ls=st["ls"], lw=1)
        except Exception as e:  # noqa: BLE001
            report.append(f"{st['label']} Z phi / I fit failed: {e}")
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
    save(fig, out, "fig7")




def fig8(data, out, report):
    fig, ax = plt.subplots(figsize=(4.8, 3.8))
    for name, d in data.items():
        st = STYLE[name]
        s = d["steady"] == 1
        for col, mk, lab in (("gn_norm", "o", "n"), ("gs_norm", "s", "s")):
            ax.errorbar(d["I"][s], d[col][s], yerr=d[col + "_err"][s], fmt=mk, color=st["color"], ms=3,
                        mfc="none" if col == "gs_norm" else st["color"], label=rf"{st['label']} $\Gamma_{lab}$")
            for lo, draw in ((0.0, False), (INERTIAL_MIN_I, True)):
                keep = s & (d["I"] >= lo)
                try:
                    f = fits.power_law(d["I"][keep], d[col][keep], d[col + "_err"][keep])
                    report.append(fits.describe(f"{st['label']} <Gamma_{lab}>/Gamma~ = A I^alpha, I >= {lo:g}", f))
                    if draw:
                        xs = np.logspace(math.log10(d["I"][keep].min()), math.log10(d["I"][keep].max()), 20)
                        ax.plot(xs, f["params"]["A"] * xs ** f["params"]["alpha"], color=st["color"], ls=st["ls"],
                                lw=0.8)
                except Exception as e:  # noqa: BLE001
                    report.append(f"{st['label']} power law of Gamma_{lab} (I >= {lo:g}) failed: {e}")
    d = data["ds1"]
    s = d["steady"] == 1
    if np.any(s):  # slope-1 guide through the lowest-I sliding point (the quasi-static trend)
        i0 = np.argmin(d["I"][s])
        xs = np.array([d["I"][s][i0], d["I"][s][i0] * 30])
        ax.plot(xs, d["gs_norm"][s][i0] * xs / xs[0], "k:", lw=1.2, label=r"$\propto I$")
    ax.set_yscale("log")
    decorate(ax, r"$\langle\Gamma\rangle/\tilde\Gamma$", "8: dissipation rates (log-log)", legend=6)
    save(fig, out, "fig8")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ds1", required=True)
    ap.add_argument("--ds2", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    data = {"ds1": load(args.ds1), "ds2": load(args.ds2)}
    for name, d in data.items():
        if not len(d.get("I", [])):
            raise SystemExit(f"figures.py: no finished points in the {name} table")
    os.makedirs(args.out, exist_ok=True)
    CAPTION[0] = caption(data)
    report = []
    fig3b(data, args.out)
    fig4(data, args.out, report)
    fig5(data, args.out, report)
    fig6(data, args.out)
    fig7(data, args.out, report)
    fig8(data, args.out, report)
    for name, d in data.items():
        s = d["steady"] == 1
        lo = np.argmin(d["I"])
        report.append(f"{STYLE[name]['label']}: {s.sum()} of {len(s)} points steady; lowest I {d['I'][lo]:.3g}: "
                      f"phi {d['phi'][lo]:.4f}, Z {d['Z'][lo]:.3f}, mu {d['mu7_of_means'][lo]:.4f}")
    with open(os.path.join(args.out, "fits.md"), "w") as f:
        f.write("# Fits (tools/figures.py)\n\n" + "\n".join(f"- {r}" for r in report) + "\n")
    print("\n".join(report))


if __name__ == "__main__":
    main()
