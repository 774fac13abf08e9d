"""compute dissipation: bad input gets a LIGGGHTS ERROR naming the style and
the keyword (or the cause). Each case runs as its own LIGGGHTS process on a
tiny lattice cell."""
import harness

C = "compute d flow dissipation"
USE = "\nthermo_style custom step c_d[1]"
CASES = [
    ("unknown keyword", C + " sample 3" + USE, "keyword 'sample': unknown keyword"),
    ("missing value", C + " every" + USE, "keyword 'every': missing value"),
    ("bad every", C + " every 0" + USE, "keyword 'every': must be >= 1"),
    ("non-integer every", C + " every 2.5" + USE, "keyword 'every': expected an integer"),
    ("negative start", C + " start -5" + USE, "keyword 'start': must be >= 0"),
    ("bad on/off", C + " tangential_damping maybe" + USE, "keyword 'tangential_damping': expected 'on' or 'off'"),
    ("unknown wall fix", C + " wall nosuch" + USE, "keyword 'wall': fix 'nosuch' does not exist"),
    ("wall fix of another style", C + " wall integ" + USE, "keyword 'wall': fix 'integ' is not a fix pressure/wall"),
    ("empty group", "compute d empty dissipation" + USE, "group 'empty' has no atoms"),
]

checks = harness.Checks("test_dissipation_bad_input")
for name, extra, expect in CASES:
    res = harness.run(harness.lattice_script(extra=extra), timeout=120)
    errs = res.errors()
    ok = res.returncode != 0 and any("compute dissipation" in e and expect in e for e in errs)
    checks.check(ok, f"{name}: exit {res.returncode}, {errs[:1] or res.output[-300:]}")

# Wrong contact law, and no pair style at all.
base = harness.lattice_script(extra=C + USE)
wrong = base.replace("pair_style gran model hertz/stiffness tangential history tangential_damping off",
                     "pair_style gran model hooke/stiffness tangential history")
res = harness.run(wrong, timeout=120)
checks.check(res.returncode != 0 and any("compute dissipation" in e and "contact law is not supported" in e
                                         for e in res.errors()), f"hooke contact law refused: {res.errors()[:1]}")
nopair = base.replace("pair_style gran model hertz/stiffness tangential history tangential_damping off\npair_coeff * *\n", "")
res = harness.run(nopair, timeout=120)
checks.check(res.returncode != 0 and any("compute dissipation" in e and "no pair style" in e for e in res.errors()),
             f"no pair style refused: {res.errors()[:1]}")
res = harness.run(base, timeout=120)
checks.check(res.returncode == 0, f"valid arguments run: exit {res.returncode} {res.errors()[:1]}")
checks.done()
