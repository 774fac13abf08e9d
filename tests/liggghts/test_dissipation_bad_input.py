"""compute dissipation: bad input gets a LIGGGHTS ERROR naming the style and
the keyword (or the cause). Each case runs as its own LIGGGHTS process on a
tiny lattice cell (two at a time: harness.run_many)."""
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

# Contact laws it does not support: each refused with an ERROR that names what
# the pair style uses and lists the supported laws. The extra properties are
# those the refused models need, so that LIGGGHTS itself accepts the script.
base = harness.lattice_script(extra=C + USE)
PAIR = "pair_style gran model hertz/stiffness tangential history tangential_damping off"
PROPS = """fix p1 all property/global youngsModulus peratomtype 5e7
fix p2 all property/global poissonsRatio peratomtype 0.3
fix p3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix p4 all property/global characteristicVelocity scalar 1.0
fix p5 all property/global cohesionEnergyDensity peratomtypepair 1 3000
fix p6 all property/global coefficientRollingFriction peratomtypepair 1 0.1
fix p7 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.1
fix p8 all property/global coefficientMaxElasticStiffness peratomtypepair 1 2.
fix p9 all property/global coefficientAdhesionStiffness peratomtypepair 1 0.2
fix p10 all property/global coefficientPlasticityDepth peratomtypepair 1 0.05
"""
SUPPORTED = "supported: pair_style gran model hertz | hertz/stiffness | hooke | hooke/stiffness, tangential history | " \
            "no_history, without cohesion and rolling_friction, surface default"
REFUSED = [
    ("hertz tangential history cohesion sjkr", "cohesion sjkr"),
    ("hertz tangential history rolling_friction cdt", "rolling_friction cdt"),
    ("hertz tangential history rolling_friction epsd2", "rolling_friction epsd2"),
    ("hertz tangential history surface multicontact", "surface multicontact"),
    ("hooke/hysteresis tangential history", "model hooke/hysteresis"),
    ("hertz tangential history cohesion sjkr rolling_friction epsd", "cohesion sjkr, rolling_friction epsd"),
]
nopair = base.replace("pair_style gran model hertz/stiffness tangential history tangential_damping off\npair_coeff * *\n", "")
# multicontact needs its fix (as in LIGGGHTS' hydrogel_multicontact tutorial)
scripts = ([harness.lattice_script(extra=extra) for _, extra, _ in CASES] +
           [base.replace(PAIR, PROPS + "pair_style gran model " + law +
                         ("\nfix mc all multicontact/halfspace geometric_prefactor 1.125" if "multicontact" in law else ""))
            for law, _ in REFUSED] + [nopair, base])
results = harness.run_many([dict(script=sc, timeout=120) for sc in scripts])
checks = harness.Checks("test_dissipation_bad_input")
for (name, extra, expect), res in zip(CASES, results):
    errs = res.errors()
    ok = res.returncode != 0 and any("compute dissipation" in e and expect in e for e in errs)
    checks.check(ok, f"{name}: exit {res.returncode}, {errs[:1] or res.output[-300:]}")
for (law, named), res in zip(REFUSED, results[len(CASES):]):
    errs = [e for e in res.errors() if "compute dissipation" in e]
    checks.check(res.returncode != 0 and any("contact law is not supported: " + named + " (" in e and SUPPORTED in e
                                             for e in errs),
                 f"{law}: refused naming '{named}' and the supported laws: {(errs or res.errors())[:1]}")
res = results[-2]
checks.check(res.returncode != 0 and any("compute dissipation" in e and "no pair style" in e for e in res.errors()),
             f"no pair style refused: {res.errors()[:1]}")
res = results[-1]
checks.check(res.returncode == 0, f"valid arguments run: exit {res.returncode} {res.errors()[:1]}")
checks.done()
