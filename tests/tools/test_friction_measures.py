"""studies/hurley2015/friction_measures.py --targets: issue 12's three targets decided
per point (within the relative limit, or within 2 standard errors where the
target allows it and the error is at most half the limit: a noisier point is
undetermined, not met), unsteady points left out, every miss named, and a
table without the balance columns said to be unmeasured, not passed."""
import friction_measures as fm

from checklist import Checklist

check = Checklist("test_friction_measures")


def row(I, steady=1, **r):
    out = {"I": str(I), "steady": str(steady)}
    for key in ("r_energy", "r_momentum", "r_eq6"):
        v, e = r.get(key, (0.0, 0.001))
        out[key], out[key + "_err"] = str(v), str(e)
    return out


rows = [row(0.01),
        row(0.1, r_momentum=(0.019, 0.001)),       # within 2 %
        row(0.3, r_momentum=(0.03, 0.016)),        # within 2 standard errors, but those are 1.6 %: undetermined
        row(0.5, r_momentum=(0.03, 0.01), r_eq6=(-0.025, 0.012)),  # misses both (3 sigma; 2.08 sigma)
        row(0.7, r_energy=(0.012, 0.02)),          # energy: 1.2 % misses whatever its error
        row(0.9, steady=0, r_energy=(0.5, 0.0))]   # not steady: not counted
text = fm.targets(rows)
lines = text.splitlines()
energy = next(ln for ln in lines if ln.startswith("- energy closure"))
momentum = next(ln for ln in lines if ln.startswith("- momentum balance"))
eq6 = next(ln for ln in lines if ln.startswith("- Eq. 6"))
check(lines[0].startswith("5 steady points of 6, I = 0.01 .. 0.7"), f"unsteady points left out ({lines[0]})")
check("met at 4 of 5" in energy and "**missed** at I = 0.7 (+1.20 ± 2.00 %)" in energy,
      f"energy: 1 % of the wall work, no allowance for the error ({energy})")
check("met at 3 of 5" in momentum and "**missed** at I = 0.5 (+3.00 ± 1.00 %)" in momentum and
      "undetermined (standard error above half the limit) at I = 0.3 (+3.00 ± 1.60 %)" in momentum and
      "0.3" not in momentum.split("missed")[1],
      f"momentum: 2 % or 2 standard errors of at most 1 %; +3.0 ± 1.6 % is undetermined, not met ({momentum})")
check("nearest its limit +3.00 ± 1.00 % at I = 0.5" in momentum, "momentum: the point furthest beyond its allowance is named")
check("met at 4 of 5" in eq6 and "undetermined (standard error above half the limit) at I = 0.5 (-2.50 ± 1.20 %)" in eq6,
      f"Eq. 6: 2.5 ± 1.2 % is undetermined ({eq6})")
check(fm.meets(0.0199, 0.0099, 0.02, 2.0) is True and fm.meets(0.0201, 0.0099, 0.02, 2.0) is False and
      fm.meets(0.0, 0.0101, 0.02, 2.0) is False and fm.determined(0.0101, 0.02, 2.0) is False,
      "the edges: 1.99 % meets and 2.01 % misses with an error of 0.99 %; an error of 1.01 % decides nothing")
check(fm.meets(0.054, 0.031, 0.02, 2.0) is False, "+5.4 ± 3.1 % (reported as met before) is not met")
old = [{"I": "0.1", "steady": "1"}]
check(fm.targets(old).count("not measured") == 3, "a table before the balance columns: not measured, not met")
check(fm.targets([row(0.1, steady=0)]) == "No steady points.\n", "no steady points: said")
check.finish()
