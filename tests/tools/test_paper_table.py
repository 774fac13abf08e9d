"""studies/hurley2015/paper_table.py: the verdict of a number against the paper's (within
2 of our standard errors plus the precision the paper states it with), the
measured preset terms of the causes on synthetic tables with known offsets
and exponents; the table's layout (quantity | paper | ours ± sigma | verdict
[n], the causes as numbered notes below it) with the verdicts and the notes
of synthetic tables whose exponent differs from the paper's, once by a term
the paper-size table accounts for and once not; --summary's verdicts and
notes numbered as the full table's; the committed
results/figures-fast/paper_table.md is what the script makes of the committed
tables; and a table without rows (a sweep not started) is refused with one
line naming it, not a traceback (test_table_readers: the other broken
tables)."""
import csv
import math
import os
import re
import tempfile

import numpy as np
import paper_table as pt
from friction.sweep import TABLE_COLUMNS

import commands
from checklist import Checklist

check = Checklist("test_paper_table")


# 0.585 +- 0.001 against ~0.59 (precision 0.01): |d| 0.005 <= 2 * 0.001 + 0.01
check(pt.verdict(0.585, 0.001, 0.59, 0.01) == "agrees", "within 2 sigma plus the paper's precision: agrees")
# 0.56 +- 0.001: |d| 0.03 > 0.012, 30 sigma
v = pt.verdict(0.56, 0.001, 0.59, 0.01)
check(v.startswith("differs by -0.03") and "(30 sigma)" in v, f"outside: differs, with the distance in sigma ({v})")
# the errors count: 0.56 +- 0.015 agrees (0.03 <= 0.04)
check(pt.verdict(0.56, 0.015, 0.59, 0.01) == "agrees", "a larger error widens the band")
# the band is 2 sigma, not more: 0.56 +- 0.01 against 0.59 (precision 0.005): 0.03 > 0.025, 3 sigma
check(pt.verdict(0.56, 0.01, 0.59, 0.005) == "differs by -0.03 (3 sigma)", "3 sigma outside the precision: differs")
check(pt.verdict(0.56, 0.01, 0.59, 0.015) == "agrees", "the paper's precision widens the band: 0.03 <= 0.035")
check(pt.verdict(float("nan"), 0.1, 0.59, 0.01) == "-" and pt.verdict(None, 0.1, 0.59, 0.01) == "-",
      "no value (a failed fit): '-'")
v = pt.verdict(0.585, 0.001, 0.59, 0.01, lowest_I=0.04)
check(v.startswith("agrees") and "range incomplete (lowest I 0.04)" in v,
      f"quasi-static values from points above I = {pt.QUASI_STATIC_I}: flagged ({v})")
check("range incomplete" not in pt.verdict(0.585, 0.001, 0.59, 0.01, lowest_I=0.001),
      "from points down to I = 0.001: not flagged")
check(pt.verdict(0.5, 0.0, 0.4, 0.05) == "differs by +0.1", "no error (a derived limit): the distance only")

# cause(): the preset term can account for a difference of the same sign and size
term = (+0.02, 0.001, "here")
c = pt.cause(term, 0.62, 0.001, 0.59, 0.01)
check(c.endswith("can account for the difference"), f"a term of the difference's sign and size: can account ({c})")
c = pt.cause((-0.02, 0.001, "here"), 0.62, 0.001, 0.59, 0.01)
check(c.endswith("not the preset (difference +0.03)"), f"a term of the other sign: not the preset ({c})")
c = pt.cause((+0.002, 0.001, "here"), 0.62, 0.001, 0.59, 0.01)
check("not the preset" in c, f"a term far too small: not the preset ({c})")
c = pt.cause(term, 0.592, 0.001, 0.59, 0.01)
check(c == "preset term +0.02 ± 0.001 (here)", f"an agreeing number: the term only ({c})")
check("not measured" in pt.cause(None, 0.62, 0.001, 0.59, 0.01), "no paper-size points: says so")

# preset_terms(): tables with y = A I^a (different a), phi offset by a known amount
I = np.array([0.03, 0.1, 0.3])


def table(alpha_n, alpha_s, dphi, z, mu, steady=1):
    n = len(I)
    t = {"I": I.copy(), "point": np.array([12, 17, 21]), "steady": np.full(n, steady),
         "phi": 0.58 - 0.14 * I + dphi, "Z": np.full(n, z), "mu7_of_means": np.full(n, mu),
         "gn_norm": 0.5 * I ** alpha_n, "gs_norm": 0.3 * I ** alpha_s, "zphi_over_i": 2.0 * I ** -1.5}
    for k in list(t):
        if k not in ("point", "steady"):
            t[k + "_err"] = 0.01 * np.abs(t[k]) + 1e-12
    return t


terms = pt.preset_terms(table(2.5, 1.8, 0.004, 3.5, 0.40), table(2.4, 1.7, 0.0, 3.6, 0.39))
check(abs(terms["phi"][0] - 0.004) < 1e-12, f"phi term = the offset 0.004 ({terms['phi'][0]:.6g})")
check(abs(terms["gn"][0] - 0.1) < 1e-9 and abs(terms["gs"][0] - 0.1) < 1e-9,
      f"exponent terms = 2.5 - 2.4 and 1.8 - 1.7 ({terms['gn'][0]:.6g}, {terms['gs'][0]:.6g})")
check(abs(terms["Z"][0] + 0.1) < 1e-12 and abs(terms["mu1"][0] - 0.01) < 1e-12,
      f"Z and mu terms at the lowest common point ({terms['Z'][0]:.6g}, {terms['mu1'][0]:.6g})")
check(abs(terms["s1"][0]) < 1e-12 and abs(terms["s2"][0]) < 1e-12, "equal Z phi/I slopes: zero slope terms")
check("not steady" not in terms["phi"][2], "all paper-size points steady: not flagged")
terms = pt.preset_terms(table(2.5, 1.8, 0.0, 3.5, 0.40), table(2.4, 1.7, 0.0, 3.6, 0.39, steady=0))
check("3 paper-size not steady" in terms["phi"][2], f"unsteady paper-size points are named ({terms['phi'][2]})")
other = table(2.4, 1.7, 0.0, 3.6, 0.39)
other["point"] = np.array([1, 2, 3])
check(pt.preset_terms(table(2.5, 1.8, 0.0, 3.5, 0.40), other) == {}, "no common points: no terms")

# preset_terms() at equal measured I: the cheap table's points sit 3 % higher in I than the
# paper-size ones of the same index; levels linear in log I are interpolated exactly to the
# paper-size I, so the terms are the offsets alone, not the offset plus the I shift.
Ic = np.array([0.01, 0.03, 0.1, 0.3, 1.0]) * 1.03
Ir = np.array([0.03, 0.1, 0.3])


def loglin(I, pts, off):
    n = len(I)
    t = {"I": I.copy(), "point": np.array(pts), "steady": np.full(n, 1),
         "phi": 0.55 - 0.02 * np.log(I) + off, "Z": 4.0 + 0.3 * np.log(I) + off,
         "mu7_of_means": 0.5 + 0.05 * np.log(I) + off,
         "gn_norm": 0.5 * I ** 2.4, "gs_norm": 0.3 * I ** 1.8, "zphi_over_i": 2.0 * I ** -1.5}
    for k in list(t):
        if k not in ("point", "steady"):
            t[k + "_err"] = 0.01 * np.abs(t[k]) + 1e-12
    return t


terms = pt.preset_terms(loglin(Ic, [7, 12, 17, 21, 25], 0.002), loglin(Ir, [12, 17, 21], 0.0))
for k in ("phi", "Z", "mu1", "mu2"):
    check(abs(terms[k][0] - 0.002) < 1e-12 and "at equal I" in terms[k][2],
          f"{k}: term at equal I = the offset 0.002 ({terms[k][0]:.6g}; {terms[k][2]})")
same = pt.preset_terms(loglin(Ic[1:4], [12, 17, 21], 0.002), loglin(Ir, [12, 17, 21], 0.0))
check(abs(same["mu1"][0] - (0.002 + 0.05 * math.log(1.03))) < 1e-12 and "outside" in same["mu1"][2],
      f"paper-size I below the cheap steady range: same point, named ({same['mu1'][0]:.6g}; {same['mu1'][2]})")
check(abs(same["mu2"][0] - 0.002) < 1e-12 and "at equal I" in same["mu2"][2],
      f"inside the range at the top end: at equal I ({same['mu2'][0]:.6g})")

# the exponents' term: two curved rate laws (local exponent rising with I, as measured)
# whose ratio is I^0.05 up to a 1 % alternating scatter; the term is the ratio's exponent,
# with an error set by that scatter, not by the shared curvature
Iq = np.array([0.003, 0.03, 0.1, 0.3, 0.86])
ref5 = loglin(Iq, [4, 12, 17, 21, 25], 0.0)
ref5["gn_norm"] = 0.5 * np.exp(1.8 * np.log(Iq) + 0.08 * np.log(Iq) ** 2)
ref5["gn_norm_err"] = 0.01 * ref5["gn_norm"]
cheap5 = loglin(Iq, [4, 12, 17, 21, 25], 0.0)
cheap5["gn_norm"] = ref5["gn_norm"] * Iq ** 0.05 * (1 + 0.01 * np.array([1, -1, 1, -1, 1]))
cheap5["gn_norm_err"] = 0.01 * cheap5["gn_norm"]
terms = pt.preset_terms(cheap5, ref5)
old_err = math.hypot(pt._alpha(cheap5, np.arange(5), "gn_norm")[1], pt._alpha(ref5, np.arange(5), "gn_norm")[1])
check(abs(terms["gn"][0] - 0.05) < 2 * terms["gn"][1] < 0.02 and "exponent of fast / paper-size" in terms["gn"][2],
      f"exponent term from the ratio: {terms['gn'][0]:.4f} ± {terms['gn'][1]:.4f}, true 0.05 ({terms['gn'][2]})")
lx = np.log(Iq)
e_abs = 1 / math.sqrt(np.sum((lx - lx.mean()) ** 2) / (2 * 0.01 ** 2))  # equal sigma_log = sqrt(2) %
check(terms["gn"][1] >= e_abs * (1 - 1e-9), f"the error is at least the points' own ({terms['gn'][1]:.4f} >= {e_abs:.4f})")
check(terms["gn"][1] < old_err / 3,
      f"its error is the ratio's scatter, not the shared curvature ({terms['gn'][1]:.4f} against {old_err:.4f})")

# merge(): the rows of two paper-size tables, a point in both from the second; a missing column is NaN
ta, tb = table(2.4, 1.7, 0.0, 3.6, 0.39), table(2.4, 1.7, 0.0, 3.6, 0.39)
tb["point"] = np.array([21, 25, 4])
tb["I"] = np.array([0.33, 0.9, 0.003])
tb["Z"] = np.array([1.0, 0.5, 4.0])
tb["mu_total_of_means"] = np.full(3, 0.5)
m = pt.merge([ta, tb])
check(list(m["point"].astype(int)) == [4, 12, 17, 21, 25] and m["Z"][3] == 1.0 and m["Z"][1] == 3.6,
      f"merge: points {list(m['point'].astype(int))}, sorted by I, point 21 from the last table")
check(np.isnan(m["mu_total_of_means"][1]) and m["mu_total_of_means"][0] == 0.5, "merge: a column one table lacks is NaN")
check(pt.merge([{}]) == {}, "merge of empty tables: empty")

# agreement_limit(): DS2's mu 1 % below DS1's up to I = 0.1, 3 % at 0.2, 10 % above (errors 0.001)
Ia = np.array([0.01, 0.03, 0.1, 0.2, 0.4])
mu1 = np.array([0.36, 0.38, 0.42, 0.48, 0.56])
d_1 = {"I": Ia, "steady": np.ones(5), "mu7_of_means": mu1, "mu7_of_means_err": np.full(5, 0.001)}
d_2 = dict(d_1, mu7_of_means=mu1 / np.array([1.01, 1.01, 1.01, 1.03, 1.10]))
check(pt.agreement_limit(d_1, d_2) == 0.1, f"2 sigma or 2 %: agree below I = 0.1 ({pt.agreement_limit(d_1, d_2)})")
check(pt.agreement_limit(d_1, d_2, rel=0.05, nsig=None) == 0.2, "within 5 %: below I = 0.2")

# curvature(): a broken power law, exponent 1 below I = 0.05 and 2 above, gives 1 and 2 at the ends
Ib = np.logspace(-3, 0, 13)
yb = np.where(Ib < 0.05, Ib / 0.05, (Ib / 0.05) ** 2)
c = pt.curvature(Ib, yb, 0.01 * yb)
check("1.00 ± 0.00 (I <= 0.03, 6 pts)" in c and "2.00 ± 0.00 (I >= 0.3, 3 pts)" in c,
      f"local exponents at the two ends of a broken power law ({c})")
check("too few points" in pt.curvature(Ib[5:], yb[5:], 0.01 * yb[5:]), "fewer than 3 points at an end: says so")

# summary(): the condensed table of docs/results.md carries the same fits
Is = np.logspace(-3, 0, 13)
# (Z of the Eq. 10 form: a Z that form cannot follow makes each Eq. 10 fit run to its evaluation limit, seconds)
syn = {"I": Is, "point": np.arange(13), "steady": np.ones(13), "phi": 0.58 - 0.14 * Is, "Z": -0.14 + 0.6 / (0.15 + Is),
       "mu7_of_means": 0.35 + 0.3 / (1 + 0.3 / Is), "gn_norm": 0.5 * Is ** 2.4, "gs_norm": 0.3 * Is ** 1.87,
       "zphi_over_i": np.where(Is < 0.1, (Is / 0.1) ** -1.0, (Is / 0.1) ** -2.0), "preset": np.array(["x"] * 13)}
for k in [k for k in syn if k not in ("point", "steady", "preset")]:
    syn[k + "_err"] = 0.002 * np.abs(syn[k]) + 1e-12
s = pt.summary(syn, syn)
lines = {ln.split(" | ")[0].lstrip("| "): ln for ln in s.splitlines()}
check("| 2.40 ± 0.00 | 2.40 ± 0.00 |" in lines["<Gamma_n>/Gamma~ exponent, all I done"]
      and "| 1.87 ± 0.00 |" in lines["<Gamma_s>/Gamma~ exponent, all I done"],
      "summary: the exponents of pure power laws (2.4, 1.87) in both columns")
check("| 0.580 (I = 0.001) |" in lines["phi at the lowest I (quasi-static)"] and "0.5800 ± 0.0000" in s,
      "summary: phi at the lowest I and Eq. 11's intercept")
check("-1.00, -2.00, 0.100" in lines["Z phi/I slopes, crossing"], "summary: slopes -1, -2 crossing at I = 0.1")
check("0.350, 0.65, 0.30" in lines["Jop fit mu1, mu2, I0"], "summary: the Jop parameters of the table's own law")
check("| 1 (2 sigma or 2 %); 1 (within 5%) |" in lines["DS1 ~ DS2 in mu below I"],
      "summary: identical sets agree up to the largest I")
check(s.startswith("| quantity | paper | DS1 x | DS2 x | verdict |"), "summary: the preset in the column heads")
check(re.search(r"\| DS1: agrees \[\d+\]; DS2: agrees \[\d+\] \|$", lines["<Gamma_n>/Gamma~ exponent, all I done"])
      and "| DS1: agrees; DS2: agrees |" in lines["Z at the lowest I (quasi-static)"],
      "summary: the verdicts of both sets, numbered where they have a cause (no paper-size table: Z has none)")
check("; -" not in s and "s1: -" not in s and "- [4] s1:" not in s,
      f"no paper-size table: the causes say what was measured, no empty preset parts ({s.partition('Causes')[2][:300]})")

# brief(): the summary's verdicts without their distances
for full, short in (("over all I: differs by -0.207 (8 sigma)", "differs (8 sigma)"), ("agrees", "agrees"),
                    ("differs by +0.1", "differs"), ("differs by -3.2e-05 (2 sigma)", "differs (2 sigma)"),
                    ("mu1 differs by -0.0291 (20 sigma); I0 agrees", "mu1 differs (20 sigma); I0 agrees"),
                    ("agrees; range incomplete (lowest I 0.04)", "agrees; range incomplete (lowest I 0.04)")):
    check(pt.brief(full) == short, f"brief({full!r}) = {pt.brief(full)!r}, want {short!r}")

# the table and its notes: DS1's Gamma_s exponent 1.5 against the paper's 1.87 (differs);
# a paper-size table at three of its points with exponent 1.9 (term -0.4: of the
# difference's sign and size, can account for it) or 1.1 (term +0.4: not the preset)


def rates(d, alpha_s):
    t = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in d.items()}
    t["gs_norm"] = 0.3 * t["I"] ** alpha_s
    t["gs_norm_err"] = 0.002 * t["gs_norm"]
    return t


def subset(d, k):
    return {c: v[k] for c, v in d.items()}


ds1 = rates(syn, 1.5)
for ref_alpha, expect in ((1.9, "can account for the difference"), (1.1, "not the preset (difference -0.37)")):
    ref = rates(subset(syn, np.array([2, 6, 10])), ref_alpha)
    table = pt.rows(ds1, syn, ref)
    md = pt.table_md(ds1, syn, ref)
    head, _, notes = md.partition("\nCauses (measured):\n\n")
    trows = [ln for ln in head.splitlines()[2:] if ln.startswith("| ")]
    note = dict(re.findall(r"^- \[(\d+)\] (.*)$", notes, re.M))
    check(head.startswith("| quantity | paper | ours ± sigma | verdict |\n|---|---|---|---|\n")
          and len(trows) == len(table), f"one table of {len(table)} rows, four columns ({head.splitlines()[0]})")
    marks = [re.search(r" \[(\d+)\] \|$", ln) for ln in trows]
    numbered = [m.group(1) for m in marks if m]
    check(numbered == [str(n) for n in range(1, len(note) + 1)] and sorted(note, key=int) == numbered,
          f"the notes numbered 1 .. {len(note)} in the rows' order, one per row with a cause ({numbered})")
    check(all(bool(m) == (r.cause != "-") and (not m or note[m.group(1)] == r.cause) for m, r in zip(marks, table)),
          "each row's note is its cause, word for word; a row without a cause has no number")
    gs = next(ln for ln in trows if ln.startswith("| <Gamma_s>/Gamma~ exponent (DS1) |"))
    n = re.search(r" \[(\d+)\] \|$", gs).group(1)
    check(re.search(r"\| over all I: differs by -0\.37 \(\d+ sigma\) \[\d+\] \|$", gs) is not None
          and note[n].endswith(expect) and f"preset term {1.5 - ref_alpha:+.3g} ± " in note[n],
          f"Gamma_s 1.5 against 1.87, paper-size exponent {ref_alpha}: differs; its note '... {expect}' ({gs}; [{n}] "
          f"{note[n][-110:]})")
    check(re.search(r"\| <Gamma_s>/Gamma~ exponent \(DS2\) \| 1\.87 \| .* \| over all I: agrees \[\d+\] \|$",
                    head, re.M) is not None, "DS2's exponent, 1.87: agrees")
    s = pt.summary(ds1, syn, ref)
    lines = {ln.split(" | ")[0].lstrip("| "): ln for ln in s.splitlines() if ln.startswith("| ")}
    n2 = re.search(r"\| <Gamma_s>/Gamma~ exponent \(DS2\) .* \[(\d+)\] \|$", head, re.M).group(1)
    check(re.search(rf"\| DS1: differs \(\d+ sigma\) \[{n}\]; DS2: agrees \[{n2}\] \|$",
                    lines["<Gamma_s>/Gamma~ exponent, all I done"]) is not None,
          f"summary: the same verdicts, numbered as the full table ({lines['<Gamma_s>/Gamma~ exponent, all I done']})")
    snotes = dict(re.findall(r"^- \[(\d+)\] (.*)$", s, re.M))
    cited = set(re.findall(r" \[(\d+)\]", s.partition("\nCauses")[0]))
    check(set(snotes) == cited and all(note[k] == v for k, v in snotes.items()),
          f"summary: the notes it cites, each the full table's of that number ({sorted(cited, key=int)})")

# the committed table is what the script makes of the committed tables (only the layout may change by hand: none)
res = os.path.join(commands.ROOT, "results")
rc, out, err = commands.run(commands.study("paper_table", "--ds1", os.path.join(res, "ds1-fast.csv"),
                                           "--ds2", os.path.join(res, "ds2-fast.csv"), "--paper-size",
                                           os.path.join(res, "ds1-paper.csv"),
                                           os.path.join(res, "ds1-paper-balances.csv")))
with open(os.path.join(res, "figures-fast", "paper_table.md"), encoding="utf-8") as f:
    committed = f.read()
check(rc == 0 and out.partition("\n\n")[2] == committed.partition("\n\n")[2],
      "results/figures-fast/paper_table.md is current (studies/hurley2015/make-results-fast.sh's command)"
      + ("" if rc == 0 else f": {err.strip()[-200:]}"))

# a table with the header only
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "empty.csv")
    with open(path, "w", newline="") as f:
        csv.writer(f).writerow(TABLE_COLUMNS)
    for extra in ([], ["--summary"]):
        rc, out, err = commands.run(commands.study("paper_table", "--ds1", path, "--ds2", path, *extra))
        check(commands.one_line_error(rc, out, err, "--ds1", path, "no finished points") and "| " not in out,
              f"tables without rows {' '.join(extra)}: refused, no table ({err.strip()[-140:]})")
check.finish()
