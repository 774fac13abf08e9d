#!/usr/bin/python3
"""Every number the paper states, against ours from two sweep tables, with
one-sigma errors (friction.fits; steady points only).

  tools/friction studies/hurley2015/paper_table.py --ds1 results/ds1-fast.csv --ds2 results/ds2-fast.csv \
      [--paper-size TABLE ...] [--md out.md | --summary]

The output is one table, quantity | paper | ours ± sigma | verdict, each
verdict followed by the number [n] of its cause, and the causes below it as
numbered notes (- [n] ...), numbered in the rows' order; a row without a
cause (the parameters the paper does not give) has no number. --summary
prints the condensed table of docs/results.md instead: DS1 and DS2 side by
side with the same verdicts (without their distances) and the same notes,
numbered as in the full table.

Rows: quasi-static phi (phi_max of Eq. 11) and Z (the lowest-I points and
Z1 + Z2/b of Eq. 10); the exponents of <Gamma_n>/Gamma~ and <Gamma_s>/Gamma~
over I >= 0.05 and over the paper's whole range; the two slopes of Z phi / I
and their crossing; the Jop fit against Jop et al.'s glass beads; the I below
which DS1 and DS2 agree in mu; Eq. 10 and 11 parameters (the paper gives
none). The verdict compares each number with the paper's within 2
of our standard errors plus the precision the paper states it with (PAPER_TOL:
"~0.59" is taken as 0.59 ± 0.01); it says "range incomplete" where our lowest
steady I is above the paper's quasi-static end (I < 0.005).

The causes give measured terms, not guesses:
- preset: with --paper-size TABLE (DS1 points of the `paper` preset, 10,000
  grains), the same number taken from our table and from the paper-size one
  at the points both ran, cheap minus paper-size, with its error. Levels
  (phi, Z, mu) are compared at equal measured I: our table interpolated,
  linearly in log I between its steady neighbours, to the paper-size point's
  I (the same wall speed gives a ~3 % higher I in the narrow cell); outside
  our steady range, at the same point index, which the cause names. The
  exponents' term is the exponent of the ratio fast / paper-size at equal I
  (the two tables' rates share their curvature in I, which a difference of
  two separate fits would count as error); the Z phi/I slopes' term, each
  table's local slope against its own I. Where a row differs from the paper,
  it says whether this term can account for the difference (same sign, |term| + 2 err >= |difference| - the
  paper's precision) or not. The term is measured only over the paper-size
  points' I range, which it names.
- definition: for phi, the paper's "maximum quasi-static value" is a measured
  plateau, our row's number the intercept of the linear Eq. 11 over all I;
  the cause gives the measured phi at our lowest I against 0.59;
  for the exponents, the local exponent at each end of the range (fits over
  I <= 0.03 and I >= 0.3): the rates are not one power law, so one exponent
  depends on the range fitted, which the paper does not give.
What neither term accounts for is left as "not the preset" with the number:
a difference of definitions the paper does not state (its e(v) curves) or of
physics.

A fit that fails is said in its row ("fit failed: why"). The tables are
checked first: --ds1 must hold DS1 and --ds2 DS2 at a preset other than the
CI's `tiny`, and --paper-size DS1 at `paper` (--any-table compares any
tables, its verdicts not the paper's); a table that cannot be read, without
a needed column, without finished or without steady points stops it with
one line naming the file; a row with a non-finite needed number (NaN, inf)
or I <= 0 is left out with a warning naming it.
"""
import argparse
import collections
import math
import os
import re
import sys

import numpy as np

from friction import FrictionError, fits, tableio
from friction.stats import pm, steady
from friction.sweep.config import PRESETS
from markdown import emit

INERTIAL_MIN_I = 0.05
SIMILAR = 0.05  # a looser reading of the paper's "similar values for mu" (DS1 against DS2)
QUASI_STATIC_I = 0.005  # the paper's lowest I are 0.001: quasi-static values need points below this
# the precision of each number the paper states (its text gives "~0.59", "~4", "2.4", "1.87", "I ~ 0.1", "~0.4")
PAPER_TOL = {"phi": 0.01, "Z": 0.5, "gn": 0.05, "gs": 0.005, "s1": 0.1, "s2": 0.1, "Ic": 0.05, "limit": 0.05}


def differs(value, err, paper, tol):
    """True where verdict() says 'differs'."""
    if value is None or not math.isfinite(value):
        return False
    err = err if err is not None and math.isfinite(err) else 0.0
    return abs(value - paper) > 2 * err + tol


def verdict(value, err, paper, tol, lowest_I=None):
    """'agrees' / 'differs by D (N sigma)' against the paper's value within
    2 err + tol; 'range incomplete' appended when lowest_I > QUASI_STATIC_I."""
    if value is None or not math.isfinite(value):
        return "-"
    err = err if err is not None and math.isfinite(err) else 0.0
    d = value - paper
    text = "agrees" if not differs(value, err, paper, tol) else (
        f"differs by {d:+.3g}" + (f" ({abs(d) / err:.0f} sigma)" if err > 0 else ""))
    if lowest_I is not None and lowest_I > QUASI_STATIC_I:
        text += f"; range incomplete (lowest I {lowest_I:.2g})"
    return text


def fitted(f, *a):
    """The fit f(*a), or the fits.FitError saying why it failed (each row says it)."""
    try:
        return f(*a)
    except fits.FitError as e:
        return e


def ok(f):
    return not isinstance(f, fits.FitError)


# One row of the table: what rows() gives, and the key summary() finds it by
# (dataset "DS1", "DS2" or None for a row of both; key one of ROW_KEYS).
Row = collections.namedtuple("Row", "quantity paper ours verdict cause dataset key")
ROW_KEYS = ("phi", "Z", "gn_norm", "gs_norm", "slopes", "jop", "eq10", "eq11", "limit")


def failed_row(quantity, paper, f, dataset=None, key=None):
    return Row(quantity, paper, "-", f"fit failed: {f}", "-", dataset, key)


def attempt(out, quantity, paper, fit, *args, dataset=None, key=None):
    """The fit's (params, errors), or None after adding its failed row to out."""
    f = fitted(fit, *args)
    if ok(f):
        return f["params"], f["errors"]
    out.append(failed_row(quantity, paper, f, dataset, key))
    return None


def agreement_limit(d1, d2, key="mu7_of_means", rel=0.02, nsig=2.0):
    """The largest DS1 I below which DS2's mu (log-interpolated to it) agrees
    with DS1's, for every DS1 point: within nsig combined standard errors or
    within the fraction rel (nsig None: within rel only). Rows with a
    non-finite value or I <= 0 are not compared (read_table names them)."""
    I1, m1, e1 = _finite(*steady(d1, "I", key, key + "_err"))
    I2, m2, e2 = _finite(*steady(d2, "I", key, key + "_err"))
    if len(I2) < 2:
        return float("nan")
    limit = float("nan")
    for I, m, e in sorted(zip(I1, m1, e1)):
        if not I2.min() <= I <= I2.max():
            continue
        mi = np.interp(np.log(I), np.log(I2), m2)
        ei = np.interp(np.log(I), np.log(I2), e2)
        if abs(m - mi) <= max(nsig * math.hypot(e, ei) if nsig else 0.0, rel * abs(m)):
            limit = I
        else:
            break
    return limit


def _finite(I, *cols):
    """The rows of I and cols where all are finite and I > 0."""
    keep = np.isfinite(I) & (I > 0)
    for c in cols:
        keep &= np.isfinite(c)
    return [I[keep]] + [c[keep] for c in cols]


def _common(cheap, ref):
    """Indices into cheap and ref of the points both ran (same point index), by I."""
    if cheap is None or ref is None or "point" not in cheap or "point" not in ref:
        return np.array([], int), np.array([], int)
    pc, pr = list(cheap["point"].astype(int)), list(ref["point"].astype(int))
    both = sorted(set(pc) & set(pr), key=lambda k: cheap["I"][pc.index(k)])
    return np.array([pc.index(k) for k in both], int), np.array([pr.index(k) for k in both], int)


def _err(d, key):
    """The errors of key in table d; NaN where the table has none."""
    return d.get(key + "_err", np.full(len(d["I"]), np.nan))


def _diff(cheap, ref, i, j, key):
    e = math.hypot(_err(cheap, key)[i], _err(ref, key)[j])
    return float(cheap[key][i] - ref[key][j]), e


def _at_I(d, I, key):
    """d's value of key and its error at inertial number I, linear in log I
    between d's two steady neighbours; None outside d's steady range."""
    Is, v = steady(d, "I", key)
    if len(Is):
        e = _err(d, key)[d["steady"] == 1]
        keep = np.isfinite(v) & (Is > 0)
        order = np.argsort(Is[keep])
        Is, v, e = Is[keep][order], v[keep][order], e[keep][order]
    if len(Is) < 2 or not Is[0] <= I <= Is[-1]:
        return None
    x = np.log(Is)
    return float(np.interp(math.log(I), x, v)), float(np.interp(math.log(I), x, e))


def _level(cheap, ref, i, j, key):
    """Cheap minus ref in key at ref's measured I (see _at_I); at the same
    point index where ref's I is outside cheap's steady range.
    -> (term, err, at_equal_I)."""
    at = _at_I(cheap, float(ref["I"][j]), key)
    if at is None:
        return _diff(cheap, ref, i, j, key) + (False,)
    return at[0] - float(ref[key][j]), math.hypot(at[1], _err(ref, key)[j]), True


def _at_text(*flags):
    return "at equal I" if all(flags) else "same point, I outside the fast steady range"


def _ratio_alpha(cheap, ref, j, key):
    """The exponent of cheap / ref in I, fitted over ref's points j with cheap
    interpolated to each one's I (_at_I): the difference of the two tables'
    exponents, free of the curvature they share (neither is one power law, so
    each own fit's error is mostly misfit). Its error is the larger of the
    fit's scatter-scaled one and the one the points' own errors give (with a
    few points the scatter can be small by chance). FitError with fewer than
    3 such points or when the fit fails."""
    I, ratio, err = [], [], []
    for n in j:
        at = _at_I(cheap, float(ref["I"][n]), key)
        r, er = float(ref[key][n]), float(_err(ref, key)[n])
        if at is None or not (r > 0 and at[0] > 0 and math.isfinite(er) and math.isfinite(at[1])):
            continue
        I.append(float(ref["I"][n]))
        ratio.append(at[0] / r)
        err.append(at[0] / r * math.hypot(at[1] / at[0], er / r))
    if len(I) < 3:
        raise fits.FitError(f"ratio fit: {len(I)} points at equal I, 3 needed")
    f = fits.power_law(np.array(I), np.array(ratio), np.array(err))
    x, w = np.log(I), (np.array(ratio) / np.array(err)) ** 2  # weights 1 / sigma_log^2
    e_abs = 1.0 / math.sqrt(float(np.sum(w * (x - np.sum(w * x) / np.sum(w)) ** 2)))
    e_fit = f["errors"]["alpha"]
    return f["params"]["alpha"], max(e_abs, e_fit if math.isfinite(e_fit) else 0.0), len(I)


def _alpha(d, idx, key):
    """The exponent of d's key over the rows idx, with its error (FitError when it fails)."""
    f = fits.power_law(d["I"][idx], d[key][idx], d[key + "_err"][idx])
    return f["params"]["alpha"], f["errors"]["alpha"]


def _slope(d, a, b, key="zphi_over_i"):
    return float(np.log(d[key][b] / d[key][a]) / np.log(d["I"][b] / d["I"][a]))


def merge(tables):
    """One table of the rows of several (load()'s column arrays), a point
    that more than one holds taken from the last; a column a table lacks is
    NaN in its rows. Sorted by I."""
    tables = [t for t in tables if "point" in t and len(t["point"])]
    if not tables:
        return {}
    by_point = {}
    for t in tables:
        for n, k in enumerate(t["point"].astype(int)):
            by_point[k] = {c: v[n] for c, v in t.items()}
    keys = sorted({c for t in tables for c in t})
    pts = sorted(by_point, key=lambda k: by_point[k]["I"])
    out = {}
    for c in keys:
        vals = [by_point[k].get(c, np.nan) for k in pts]
        try:
            out[c] = np.array(vals, float)
        except (TypeError, ValueError):
            out[c] = np.array(vals)
    return out


def preset_terms(cheap, ref):
    """The preset's measured term of each row's number: cheap minus paper-size
    at the points both tables ran. key -> (term, err, where)."""
    i, j = _common(cheap, ref)
    if len(i) < 2:
        return {}
    where = (f"fast - paper-size over I = {ref['I'][j[0]]:.2g} .. {ref['I'][j[-1]]:.2g}, {len(i)} points"
             + ("" if np.all(ref["steady"][j] == 1) else f", {int(np.sum(ref['steady'][j] != 1))} paper-size not steady"))
    t = {}
    dphi = [_level(cheap, ref, a, b, "phi") for a, b in zip(i, j)]
    t["phi"] = (float(np.mean([x for x, _, _ in dphi])), math.sqrt(sum(e * e for _, e, _ in dphi)) / len(dphi),
                f"{where}, {_at_text(*[f for _, _, f in dphi])}")

    def level_at(n, key, what):
        x, e, eq = _level(cheap, ref, i[n], j[n], key)
        return x, e, f"{what}fast - paper-size at I = {ref['I'][j[n]]:.2g}, {_at_text(eq)}"

    t["Z"] = level_at(0, "Z", "")
    for key, name in (("gn_norm", "gn"), ("gs_norm", "gs")):
        try:
            ra = _ratio_alpha(cheap, ref, j, key)
            t[name] = (ra[0], ra[1], f"{where}; exponent of fast / paper-size at equal I, {ra[2]} points")
        except fits.FitError as why:
            try:
                (ac, ec), (ar, er) = _alpha(cheap, i, key), _alpha(ref, j, key)
                t[name] = (ac - ar, math.hypot(ec, er), f"{where}; difference of the two fits ({why})")
            except fits.FitError as e:
                t[name] = (float("nan"), float("nan"), f"{where}; not measured: {why}; {e}")
    if len(i) >= 3:
        t["s1"] = (_slope(cheap, i[0], i[1]) - _slope(ref, j[0], j[1]), float("nan"),
                   f"local slope, fast - paper-size, I = {ref['I'][j[0]]:.2g} .. {ref['I'][j[1]]:.2g}")
        t["s2"] = (_slope(cheap, i[-2], i[-1]) - _slope(ref, j[-2], j[-1]), float("nan"),
                   f"local slope, fast - paper-size, I = {ref['I'][j[-2]]:.2g} .. {ref['I'][j[-1]]:.2g}")
    t["mu1"] = level_at(0, "mu7_of_means", "mu (Eq. 7) ")
    t["mu2"] = level_at(-1, "mu7_of_means", "mu (Eq. 7) ")
    return t


def cause(term, value, err, paper, tol, proxy=""):
    """A row's cause (its note): the measured preset term, and whether it can account
    for a difference from the paper."""
    if term is None:
        return "preset term not measured (no paper-size points)"
    t, te, where = term
    te_txt = f" ± {te:.2g}" if math.isfinite(te) else ""
    text = f"preset term {t:+.3g}{te_txt} ({where}{proxy})"
    if not differs(value, err, paper, tol):
        return text
    d = value - paper
    te = te if math.isfinite(te) else 0.0
    can = t * d > 0 and abs(t) + 2 * te >= abs(d) - tol
    return text + (": can account for the difference" if can else f": not the preset (difference {d:+.3g})")


ALL_I = "over all I: "  # the exponent rows' verdict is that of the fit over all I
LOW_END, HIGH_END = 0.03, 0.3  # the two ends of the range where the local exponent is taken


def curvature(I, y, err):
    """definition (fit range): the exponent of a power-law fit over each end
    of the range (I <= LOW_END, I >= HIGH_END; three points at least): the
    rates are not one power law, so the single exponent depends on the range
    fitted, which the paper does not state."""
    ends = []
    for k, label in ((I <= LOW_END, f"I <= {LOW_END:g}"), (I >= HIGH_END, f"I >= {HIGH_END:g}")):
        if k.sum() < 3:
            return "definition (fit range): too few points at the ends to measure the local exponent"
        f = fitted(fits.power_law, I[k], y[k], err[k])
        if not ok(f):
            return f"definition (fit range): the local exponent over {label} could not be fitted ({f})"
        ends.append(f"{pm(f['params']['alpha'], f['errors']['alpha'], '.2f')} ({label}, {k.sum()} pts)")
    return "definition (fit range): the local exponent runs from " + " to ".join(ends)


def _join(*parts):
    """A cause of several parts, '; '-joined, the parts without one ('-':
    no paper-size table) left out; '-' when none is left."""
    return "; ".join(p for p in parts if p and p != "-") or "-"


def _named(k, text):
    """'k: text', or '-' for a part without a cause."""
    return "-" if text == "-" else f"{k}: {text}"


def rows(d1, d2, ref=None):
    """A Row (quantity, paper, ours, verdict, cause, dataset, key) per number
    the paper states; cause "-" where there is none."""
    terms = preset_terms(d1, ref) if ref is not None else {}
    out = []
    for name, d in (("DS1", d1), ("DS2", d2)):
        I, phi, pe, Z, ze = steady(d, "I", "phi", "phi_err", "Z", "Z_err")
        if not len(I):
            continue
        proxy = "" if name == "DS1" else "; DS1's term, no paper-size DS2 points"

        def why(key, value, err, paper, tol):
            return cause(terms.get(key), value, err, paper, tol, proxy) if terms else "-"

        lo = np.argmin(I)
        f = fitted(fits.solid_fraction, I, phi, pe)
        if not ok(f):
            out.append(failed_row(f"quasi-static phi ({name})", "~0.59", f, name, "phi"))
        else:
            v, e = f["params"]["phi_max"], f["errors"]["phi_max"]
            plateau = _join(f"definition: the measured phi at I = {I[lo]:.2g}, {phi[lo]:.4f}, "
                            + verdict(phi[lo], pe[lo], 0.59, PAPER_TOL["phi"], I[lo]),
                            why("phi", v, e, 0.59, PAPER_TOL["phi"]))
            out.append(Row(f"quasi-static phi ({name})", "~0.59",
                           pm(v, e, ".4f") + f" (Eq. 11 intercept); phi at I = {I[lo]:.2g}: {phi[lo]:.4f}",
                           verdict(v, e, 0.59, PAPER_TOL["phi"], I[lo]), plateau, name, "phi"))
        f = fitted(fits.coordination, I, Z, ze)
        zq = f"Z1 + Z2/b = {f['params']['Z1'] + f['params']['Z2'] / f['params']['b']:.2f}" if ok(f) else \
            f"Z1 + Z2/b: fit failed ({f})"
        out.append(Row(f"quasi-static Z ({name})", "~4", f"{Z[lo]:.2f} at I = {I[lo]:.2g}; {zq}",
                       verdict(Z[lo], ze[lo], 4.0, PAPER_TOL["Z"], I[lo]), why("Z", Z[lo], ze[lo], 4.0, PAPER_TOL["Z"]),
                       name, "Z"))
        for col, paper in (("gn_norm", "2.4"), ("gs_norm", "1.87")):
            Ic, y, ye = steady(d, "I", col, col + "_err")
            parts, whole = [], None
            for lo_I, label in ((INERTIAL_MIN_I, f"I >= {INERTIAL_MIN_I:g}"), (0.0, "all I (the paper's range)")):
                k = Ic >= lo_I
                f = fitted(fits.power_law, Ic[k], y[k], ye[k])
                if ok(f):
                    parts.append(f"{pm(f['params']['alpha'], f['errors']['alpha'], '.2f')} ({label}, {k.sum()} pts)")
                    if lo_I == 0.0:
                        whole = f
                else:
                    parts.append(f"fit failed ({label}: {f})")
            a, ae = (whole["params"]["alpha"], whole["errors"]["alpha"]) if whole else (float("nan"), 0.0)
            out.append(Row(f"<Gamma_{col[1]}>/Gamma~ exponent ({name})", paper, "; ".join(parts) or "-",
                           ALL_I + verdict(a, ae, float(paper), PAPER_TOL[col[:2]], Ic.min()) if whole
                           else "fit failed over all I",
                           _join(curvature(Ic, y, ye), why(col[:2], a, ae, float(paper), PAPER_TOL[col[:2]]))
                           if whole else "-", name, col))
        got = attempt(out, f"Z phi/I slopes, crossing ({name})", "-1, -2, I ~ 0.1", fits.two_slopes,
                      *steady(d, "I", "zphi_over_i", "zphi_over_i_err"), dataset=name, key="slopes")
        if got:
            p, e = got
            checks = (("s1", -1.0), ("s2", -2.0), ("Ic", 0.1))
            out.append(Row(f"Z phi/I slopes, crossing ({name})", "-1, -2, I ~ 0.1",
                           f"{pm(p['s1'], e['s1'], '.2f')}, {pm(p['s2'], e['s2'], '.2f')}, "
                           f"I_c = {pm(p['Ic'], e['Ic'], '.3f')}" if "Ic" in p else "-",
                           "; ".join(f"{k} {verdict(p[k], e[k], v, PAPER_TOL[k])}" for k, v in checks if k in p),
                           _join(*(_named(k, why(k, p[k], e[k], v, PAPER_TOL[k])) for k, v in checks[:2] if k in p)),
                           name, "slopes"))
        got = attempt(out, f"Jop fit mu1, mu2, I0 ({name})", "glass beads (Jop et al.): 0.38, 0.64, 0.279", fits.jop,
                      *steady(d, "I", "mu7_of_means", "mu7_of_means_err"), dataset=name, key="jop")
        if got:
            p, e = got
            checks = (("mu1", 0.38), ("mu2", 0.64), ("I0", 0.279))
            out.append(Row(f"Jop fit mu1, mu2, I0 ({name})", "glass beads (Jop et al.): 0.38, 0.64, 0.279",
                           f"{pm(p['mu1'], e['mu1'])}, {pm(p['mu2'], e['mu2'])}, {pm(p['I0'], e['I0'])}",
                           "; ".join(f"{k} {verdict(p[k], e[k], v, 0.0)}" for k, v in checks),
                           _join("physics: other grains (Jop et al.'s glass beads, the paper's comparison)",
                                 *(_named(k, why(k, p[k], e[k], v, 0.0)) for k, v in checks[:2])), name, "jop"))
        for key, quantity, fit, args, shown in (("eq10", f"Eq. 10 Z1, Z2, b ({name})", fits.coordination, (I, Z, ze),
                                                 (("Z1", ".2f"), ("Z2", ".3f"), ("b", ".3f"))),
                                                ("eq11", f"Eq. 11 phi_max, m ({name})", fits.solid_fraction,
                                                 (I, phi, pe), (("phi_max", ".4f"), ("m", ".3f")))):
            f = fitted(fit, *args)
            out.append(failed_row(quantity, "not given", f, name, key) if not ok(f) else Row(
                quantity, "not given", ", ".join(pm(f["params"][k], f["errors"][k], spec) for k, spec in shown),
                "-", "-", name, key))
    lim = agreement_limit(d1, d2)
    loose = agreement_limit(d1, d2, rel=SIMILAR, nsig=None)
    out.append(Row("DS1 and DS2 agree in mu below I", "~0.4", f"{lim:.3g} (2 sigma or 2 %)",
                   verdict(lim, 0.0, 0.4, PAPER_TOL["limit"]),
                   f"definition (the paper's \"similar\" is not quantified): within {SIMILAR:.0%} below I = {loose:.3g}, "
                   + verdict(loose, 0.0, 0.4, PAPER_TOL["limit"])
                   + ("; preset term not measured (no paper-size DS2 points)" if terms else ""), None, "limit"))
    return out


def _exponent(I, y, e, k):
    """The power-law exponent over the rows k, '-' with fewer than 3, 'fit-failed' when its fit fails."""
    if k.sum() < 3:
        return "-"
    f = fitted(fits.power_law, I[k], y[k], e[k])
    return pm(f["params"]["alpha"], f["errors"]["alpha"], ".2f") if ok(f) else "fit-failed"


def footnoted(table):
    """The rows' causes as numbered notes: [(row, n)], n None for a row
    without a cause ("-"), and [(n, cause)]; numbered 1, 2, ... in the rows'
    order, so that the full table and summary() number them alike."""
    marked, notes = [], []
    for r in table:
        if r.cause and r.cause != "-":
            notes.append((len(notes) + 1, r.cause))
            marked.append((r, len(notes)))
        else:
            marked.append((r, None))
    return marked, notes


def brief(v):
    """A verdict without its distances ('differs by -0.207 (8 sigma)' ->
    'differs (8 sigma)'; the full table and the notes keep them) and
    without the exponent rows' 'over all I: ' (summary() says it in the row)."""
    return re.sub(r" by [+-]?[0-9.]+(e[+-]?[0-9]+)?", "", v.removeprefix(ALL_I))


def mark(text, n):
    """A verdict with its note's number: 'agrees [3]'."""
    return text if n is None else f"{text} [{n}]"


def notes_text(notes):
    """The numbered notes below a table: one line each, '- [n] cause'."""
    return "".join(f"- [{n}] {c}\n" for n, c in notes)


def table_md(d1, d2, ref=None):
    """The table: quantity | paper | ours ± sigma | verdict [n], then the
    causes as the numbered notes [n] (rows(); a row without a cause has no
    number)."""
    marked, notes = footnoted(rows(d1, d2, ref))
    text = "| quantity | paper | ours ± sigma | verdict |\n|---|---|---|---|\n"
    text += "".join(f"| {r.quantity} | {r.paper} | {r.ours} | {mark(r.verdict, n)} |\n" for r, n in marked)
    return text + ("\nCauses (measured):\n\n" + notes_text(notes) if notes else "")


def summary(d1, d2, ref=None):
    """The condensed side-by-side table of docs/results.md: paper, DS1, DS2
    (the same fits as rows(), one column per data set), and a verdict column
    with rows()' verdicts for DS1 and DS2 (brief()) and the numbers of their
    notes, which follow the table (numbered as in the full table when given
    the same tables)."""
    cols = []
    for d in (d1, d2):
        I, phi, pe, Z, ze = steady(d, "I", "phi", "phi_err", "Z", "Z_err")
        c = {}
        if len(I):
            lo = np.argmin(I)
            c["phi"] = f"{phi[lo]:.3f} (I = {I[lo]:.2g})"
            c["phi_lowest_verdict"] = verdict(phi[lo], pe[lo], 0.59, PAPER_TOL["phi"], I[lo])
            c["Z"] = f"{Z[lo]:.2f}"
            f = fitted(fits.solid_fraction, I, phi, pe)
            c["phi_max"] = pm(f["params"]["phi_max"], f["errors"]["phi_max"], ".4f") if ok(f) else f"fit failed: {f}"
            for col in ("gn_norm", "gs_norm"):
                Ic, y, ye = steady(d, "I", col, col + "_err")
                c[col] = _exponent(Ic, y, ye, Ic > 0)
                c[col + "_inertial"] = _exponent(Ic, y, ye, Ic >= INERTIAL_MIN_I)
                c[col + "_ends"] = ", ".join(_exponent(Ic, y, ye, k).split(" ")[0]
                                            for k in (Ic <= LOW_END, Ic >= HIGH_END))
            f = fitted(fits.two_slopes, *steady(d, "I", "zphi_over_i", "zphi_over_i_err"))
            if ok(f):
                p = f["params"]
                c["slopes"] = f"{p['s1']:.2f}, {p['s2']:.2f}, {p['Ic']:.3f}"
            else:
                c["slopes"] = f"fit failed: {f}"
            f = fitted(fits.jop, *steady(d, "I", "mu7_of_means", "mu7_of_means_err"))
            c["jop"] = f"{f['params']['mu1']:.3f}, {f['params']['mu2']:.2f}, {f['params']['I0']:.2f}" if ok(f) \
                else f"fit failed: {f}"
        cols.append(c)
    lim = agreement_limit(d1, d2)
    loose = agreement_limit(d1, d2, rel=SIMILAR, nsig=None)
    if math.isfinite(lim) or math.isfinite(loose):
        cols[0]["limit"] = f"{lim:.3g} (2 sigma or 2 %); {loose:.3g} (within {SIMILAR:.0%})"
    # (quantity, paper, cell key, the row of rows() whose verdict and note it shows)
    lines = [("phi at the lowest I (quasi-static)", "~0.59", "phi", "phi"),
             ("Eq. 11 intercept phi_max", "", "phi_max", "phi"),
             ("Z at the lowest I (quasi-static)", "~4", "Z", "Z"),
             ("<Gamma_n>/Gamma~ exponent, all I done", "2.4", "gn_norm", "gn_norm"),
             ("<Gamma_s>/Gamma~ exponent, all I done", "1.87", "gs_norm", "gs_norm"),
             (f"the same over I >= {INERTIAL_MIN_I:g}: Gamma_n", "", "gn_norm_inertial", None),
             (f"the same over I >= {INERTIAL_MIN_I:g}: Gamma_s", "", "gs_norm_inertial", None),
             (f"local exponents, I <= {LOW_END:g} and I >= {HIGH_END:g}: Gamma_n", "", "gn_norm_ends", None),
             ("the same: Gamma_s", "", "gs_norm_ends", None),
             ("Z phi/I slopes, crossing", "-1, -2, ~0.1", "slopes", "slopes"),
             ("Jop fit mu1, mu2, I0", "(glass beads: 0.38, 0.64, 0.279)", "jop", "jop"),
             ("DS1 ~ DS2 in mu below I", "~0.4", "limit", "limit")]
    marked, notes = footnoted(rows(d1, d2, ref))
    by_key = {(r.dataset, r.key): (r, n) for r, n in marked}
    cited = set()

    def judged(key, cell):
        """The verdict cell: rows()' verdict of each data set (the phi plateau's
        from the lowest point, as in its note) with its note's number."""
        if key is None:
            return ""
        parts = []
        for name, c in (("DS1", cols[0]), ("DS2", cols[1])):
            r, n = by_key.get((name if key != "limit" else None, key), (None, None))
            if r is None or (key == "limit" and name == "DS2"):
                continue
            v = c.get("phi_lowest_verdict", r.verdict) if cell == "phi" else r.verdict
            cited.add(n)
            parts.append(("" if key == "limit" else f"{name}: ") + mark(brief(v), n))
        return "; ".join(parts)

    head = f"| quantity | paper | DS1 {_preset(d1)} | DS2 {_preset(d2)} | verdict |\n|---|---|---|---|---|\n"
    text = head + "".join(f"| {q} | {p} | {cols[0].get(k, '-')} | {cols[1].get(k, '') if k != 'limit' else ''} "
                          f"| {judged(key, k)} |\n" for q, p, k, key in lines)
    shown = [(n, c) for n, c in notes if n in cited]
    return text + ("\nCauses (measured; the same numbers as in the full table):\n\n" + notes_text(shown)
                   if shown else "")


def _preset(d):
    return str(d["preset"][0]) if "preset" in d and len(d["preset"]) else ""


# the columns the table reads: they must be in each table and finite in each row it uses
NUMBERS = ("I", "steady", "point", "phi", "phi_err", "Z", "Z_err", "gn_norm", "gn_norm_err", "gs_norm",
           "gs_norm_err", "zphi_over_i", "zphi_over_i_err", "mu7_of_means", "mu7_of_means_err")


def warn(lines):
    for line in lines:
        print(f"paper_table.py: warning: {line}", file=sys.stderr, flush=True)


def read_table(path, option, dataset, presets, any_table):
    """The finished rows of a sweep table for `option`, checked: FrictionError
    (one line naming the file) for a file that is not a usable table, one
    without finished or without steady points, or (unless any_table) one of
    another data set or preset; rows with a non-finite number or I <= 0 are
    left out, each named in a warning."""
    try:
        t = tableio.load(path, NUMBERS + ("dataset", "preset"), NUMBERS)
    except tableio.TableError as e:
        raise FrictionError(f"{option} {e}") from None
    warn(t.warnings)
    bad_I = t["I"] <= 0
    warn(f"{path}: point {t['point'][i]:.0f} left out: I = {t['I'][i]:g} <= 0" for i in np.nonzero(bad_I)[0])
    t = t.select(~bad_I)
    tableio.require_rows(t, option)
    if not np.any(t["steady"] == 1):
        raise FrictionError(f"{option} {path}: none of its {t.nrows} finished points is steady: nothing to compare "
                            "(rerun the sweep; `tools/friction sweep run ... --recheck` extends them)")
    got = sorted({f"{a} at preset {b}" for a, b in zip(t["dataset"], t["preset"])})
    if not any_table and (set(t["dataset"]) != {dataset} or not set(t["preset"]) <= set(presets)):
        want = f"{dataset} at preset {' or '.join(presets)}" if len(presets) < 3 else f"{dataset} (not the CI's tiny)"
        raise FrictionError(f"{option} {path} holds {', '.join(got)}, not {want}: its verdicts against the paper "
                            "would mean nothing (--any-table compares it anyway)")
    return t


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ds1", required=True)
    ap.add_argument("--ds2", required=True)
    ap.add_argument("--md", default=None)
    ap.add_argument("--paper-size", default=None, nargs="+", metavar="TABLE",
                    help="DS1 tables of the paper preset (results/ds1-paper.csv ...): the preset's measured terms; "
                         "a point in more than one comes from the last")
    ap.add_argument("--summary", action="store_true",
                    help="print the condensed side-by-side table of docs/results.md instead")
    ap.add_argument("--any-table", action="store_true",
                    help="compare tables of any data set and preset (tests): the verdicts are then not the paper's")
    a = ap.parse_args(argv)
    cheap = [p for p in PRESETS if p != "tiny"]
    try:
        d1 = read_table(a.ds1, "--ds1", "ds1", cheap, a.any_table)
        d2 = read_table(a.ds2, "--ds2", "ds2", cheap, a.any_table)
        ref = merge([read_table(p, "--paper-size", "ds1", ["paper"], a.any_table) for p in a.paper_size]) \
            if a.paper_size else None
    except FrictionError as e:
        print(f"paper_table.py: {e}", file=sys.stderr)
        return 1
    if a.summary:
        sys.stdout.write(summary(d1, d2, ref))
        return 0
    text = (f"From `{os.path.relpath(a.ds1)}` and `{os.path.relpath(a.ds2)}` (steady points; one-sigma errors "
            "scaled by the reduced chi-square; verdict: within 2 of our errors plus the paper's stated precision; "
            "[n]: its measured cause, below the table):\n\n")
    return emit(text + table_md(d1, d2, ref), a.md)


if __name__ == "__main__":
    sys.exit(main())
