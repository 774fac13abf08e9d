"""DS3 (DS1's grains with rolling resistance) against DS1: how much of mu the
rolling mechanism carries (issue 26).

    tools/friction rolling --ds1 results/ds1-fast.csv --ds3 results/ds3-fast.csv --out results/figures-rolling-fast

Writes into --out:
  rolling_mu.png             mu(I) of both (Eq. 7's ratio of time means, and
                             Eq. 6 with all the contact work, mu6_of_means);
  rolling_decomposition.png  DS3's Eq. 9 terms stacked: mu_n, mu_s (-F_t.v_t),
                             mu_t (tangential damping), mu_r (the rolling
                             torques' work), against its mu7;
  rolling_state.png          Z, phi and the mean rates Gamma/Gamma~ of both;
  rolling.md                 per DS3 point: I, mu7, the terms, mu_r's share of mu6,
                             DS1's mu7 at the same I (log-linear between its
                             points), Z, phi, and the checks Eq. 6 = the
                             total-stress mu within 2 % (r_eq6) and the energy
                             residual within 1 % (r_energy), each within its
                             tolerance or 2 standard errors where the error is
                             at most half the tolerance.
Points with steady = 0 are drawn hollow, listed, and left out of the checks'
verdict. The tables are tableio's (a missing column is an error naming it).
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .errors import FrictionError  # noqa: E402

TERMS = (("mu_n", "mu_n (normal damping)"), ("mu_s_actual", "mu_s (sliding)"), ("mu_t", "mu_t (tangential damping)"),
         ("mu_r", "mu_r (rolling resistance)"))
NUMBERS = ("I", "steady", "mu7_of_means", "mu7_of_means_err", "mu6_of_means", "mu6", "mu_n", "mu_s_actual", "mu_r",
           "Z", "Z_err", "phi", "phi_err", "gn_norm", "gs_norm", "r_eq6", "r_eq6_err", "r_energy", "r_energy_err")
NEED1 = ("I", "steady", "mu7_of_means", "mu7_of_means_err", "mu6_of_means", "Z", "Z_err", "phi", "phi_err",
         "gn_norm", "gs_norm")
TOL_EQ6, TOL_ENERGY = 0.02, 0.01


def mu_t(d):
    """The tangential term that is neither sliding nor rolling: Eq. 6 with all the contact work (mu6, the
    same per-sample means as the terms) less mu_n, mu_s and mu_r: tangential damping and the sticking
    springs' work."""
    return d["mu6"] - d["mu_n"] - d["mu_s_actual"] - d["mu_r"]


def within(value, err, tol):
    """|value| <= tol, or <= 2 err where err <= tol / 2 (a statistical check needs sigma <= tol / 2)."""
    if not (math.isfinite(value) and math.isfinite(err)):
        return False
    return abs(value) <= tol or (err <= tol / 2 and abs(value) <= 2 * err)


def interp_log(x, xs, ys):
    """ys at x, linear in log x between the two nearest xs (sorted); NaN outside."""
    if not len(xs) or x < xs[0] or x > xs[-1]:
        return float("nan")
    return float(np.interp(math.log(x), np.log(xs), ys))


def _series(ax, d, y, style, label, err=None):
    s = d["steady"] == 1
    e = d[err] if err else None
    ax.errorbar(d["I"][s], d[y][s], yerr=None if e is None else e[s], fmt=style[0], color=style[1], ms=4, capsize=2,
                label=label)
    if np.any(~s):
        ax.errorbar(d["I"][~s], d[y][~s], yerr=None if e is None else e[~s], fmt=style[0], mfc="none",
                    color=style[1], ms=4, capsize=2)


def _finish(ax, ylabel, title):
    ax.set_xscale("log")
    ax.set_xlabel("I")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=9)


def figures(ds1, ds3, out, mu_roll):
    """The three figures into out."""
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    _series(ax, ds1, "mu7_of_means", ("o", "C0"), "DS1: mu (Eq. 7)", "mu7_of_means_err")
    _series(ax, ds3, "mu7_of_means", ("s", "C3"), f"DS3 (epsd2, mu_r {mu_roll:g}): mu (Eq. 7)", "mu7_of_means_err")
    _series(ax, ds1, "mu6_of_means", ("x", "C0"), "DS1: Eq. 6, all contact work")
    _series(ax, ds3, "mu6_of_means", ("+", "C3"), "DS3: Eq. 6, all contact work")
    _finish(ax, "mu", "mu(I) with and without rolling resistance")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rolling_mu.png"), dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    order = np.argsort(ds3["I"])
    x = ds3["I"][order]
    base = np.zeros(len(x))
    for (key, label), color in zip(TERMS, ("C1", "C2", "C7", "C4")):
        y = (mu_t(ds3) if key == "mu_t" else ds3[key])[order]
        ax.fill_between(x, base, base + y, color=color, alpha=0.6, label=label, step=None)
        base = base + y
    _series(ax, ds3, "mu7_of_means", ("s", "C3"), "DS3: mu (Eq. 7)", "mu7_of_means_err")
    _finish(ax, "mu", "DS3: Eq. 9, one term per mechanism (stacked)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rolling_decomposition.png"), dpi=150)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for d, style, name in ((ds1, ("o", "C0"), "DS1"), (ds3, ("s", "C3"), "DS3")):
        _series(axes[0], d, "Z", style, name, "Z_err")
        _series(axes[1], d, "phi", style, name, "phi_err")
        _series(axes[2], d, "gs_norm", style, name + ": Gamma_s / Gamma~")
        _series(axes[2], d, "gn_norm", (style[0], "C2" if name == "DS1" else "C1"), name + ": Gamma_n / Gamma~")
    _finish(axes[0], "Z", "coordination number")
    _finish(axes[1], "phi", "solid fraction")
    _finish(axes[2], "mean rate / Gamma~", "dissipation rates per contact")
    axes[2].set_yscale("log")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rolling_state.png"), dpi=150)
    plt.close(fig)


def report(ds1, ds3, mu_roll):
    """rolling.md's lines."""
    s1 = ds1["steady"] == 1
    o = np.argsort(ds1["I"][s1])
    xs1 = ds1["I"][s1][o]
    at1 = {k: ds1[k][s1][o] for k in ("mu7_of_means", "Z", "phi")}  # DS1's steady points, by I
    lines = [f"# DS3 (DS1's grains, rolling_friction epsd2, coefficientRollingFriction {mu_roll:g}) against DS1", "",
             "Generated by `tools/friction rolling` from the sweep tables. mu: Eq. 7's ratio of time means; the "
             "terms are Eq. 9's (Eq. 6 per mechanism); mu_t is Eq. 6's remainder (tangential damping and the "
             "sticking springs' work); share: mu_r / mu6 (Eq. 6 with all the contact work, the sum of the "
             "terms); DS1's mu is interpolated in log I between its steady points (- outside them). Checks: Eq. 6 with the total stress "
             f"against the total-stress mu, |r_eq6| <= {TOL_EQ6:g}; the energy residual |r_energy| <= "
             f"{TOL_ENERGY:g} (or within 2 standard errors where the error is at most half the tolerance).", "",
             "| point I | mu (DS3) | mu (DS1 at that I) | mu_n | mu_s | mu_t | mu_r | share of mu_r | Z (DS3) | "
             "Z (DS1) | phi (DS3) | phi (DS1) | r_eq6 | r_energy | steady | checks |",
             "|" + "---|" * 16]
    shares, failed, counted = [], [], 0
    for k in np.argsort(ds3["I"]):
        i = ds3["I"][k]
        one = {k: interp_log(i, xs1, v) for k, v in at1.items()}
        mu1 = one["mu7_of_means"]
        show = lambda x, spec: "-" if math.isnan(x) else format(x, spec)  # noqa: E731
        tot = ds3["mu6"][k]
        share = ds3["mu_r"][k] / tot if tot else float("nan")
        st = ds3["steady"][k] == 1
        eq6 = within(ds3["r_eq6"][k], ds3["r_eq6_err"][k], TOL_EQ6)
        en = within(ds3["r_energy"][k], ds3["r_energy_err"][k], TOL_ENERGY)
        verdict = ("ok" if eq6 and en else "FAIL: " + ", ".join(n for n, g in (("Eq. 6", eq6), ("energy", en))
                                                               if not g)) if st else "not steady"
        if st:
            counted += 1
            shares.append(share)
            if not (eq6 and en):
                failed.append(f"I = {i:.3g}")
        lines.append(f"| {i:.4g} | {ds3['mu7_of_means'][k]:.4f} ± {ds3['mu7_of_means_err'][k]:.4f} | "
                     f"{show(mu1, '.4f')} | {ds3['mu_n'][k]:.4f} | {ds3['mu_s_actual'][k]:.4f} | {mu_t(ds3)[k]:.4f} | "
                     f"{ds3['mu_r'][k]:.4f} | {share:.1%} | {ds3['Z'][k]:.3f} | {show(one['Z'], '.3f')} | "
                     f"{ds3['phi'][k]:.4f} | {show(one['phi'], '.4f')} | "
                     f"{ds3['r_eq6'][k]:+.2%} ± {ds3['r_eq6_err'][k]:.2%} | "
                     f"{ds3['r_energy'][k]:+.2%} ± {ds3['r_energy_err'][k]:.2%} | {int(st)} | {verdict} |")
    lines.append("")
    if shares:
        lines.append(f"- Steady DS3 points: {counted}; rolling resistance carries {min(shares):.1%} .. "
                     f"{max(shares):.1%} of Eq. 6's mu.")
    lines.append(f"- Checks: {counted - len(failed)} of {counted} steady points pass"
                 + (f"; failed at {', '.join(failed)}" if failed else "") + ".")
    return lines, failed


def add_parser(sub):
    p = sub.add_parser("rolling", help="DS3 (rolling resistance) against DS1: figures and rolling.md",
                       description=__doc__, formatter_class=__import__("argparse").RawDescriptionHelpFormatter)
    p.add_argument("--ds1", required=True, help="DS1's table (results/ds1-<preset>.csv)")
    p.add_argument("--ds3", required=True, help="DS3's table (results/ds3-<preset>.csv)")
    p.add_argument("--out", required=True, help="directory for the figures and rolling.md")


def main(a, out):
    from . import tableio
    from .cli import warn
    tables = {}
    for name, path, need in (("ds1", a.ds1, NEED1), ("ds3", a.ds3, NUMBERS)):
        try:
            t = tableio.load(path, need + ("dataset",), need)
        except tableio.TableError as e:
            raise FrictionError(f"--{name} {e}") from None
        warn("rolling", t.warnings)
        tableio.require_rows(t, f"--{name}")
        tables[name] = t
    ds3 = tables["ds3"]
    try:
        raw = tableio.read(a.ds3, ("rolling", "mu_roll", "status"))
    except tableio.TableError as e:
        raise FrictionError(f"--ds3 {e}") from None
    models = sorted(set(raw["rolling"][raw["status"] == "ok"]))
    if models != ["epsd2"] and models != ["cdt"]:
        raise FrictionError(f"--ds3 {a.ds3}: its finished points' rolling model is {', '.join(models) or 'none'}: "
                            "expected one rolling model (cdt or epsd2), not off")
    mu_roll = float(raw["mu_roll"][raw["status"] == "ok"][0])
    figures(tables["ds1"], ds3, a.out, mu_roll)
    lines, failed = report(tables["ds1"], ds3, mu_roll)
    with open(os.path.join(a.out, "rolling.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    out.write("\n".join(lines) + "\n")
    return 1 if failed else 0
